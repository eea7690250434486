# Sources of the control layer: target_sources(tread PRIVATE src/tread/control/<file>.cpp ...)
