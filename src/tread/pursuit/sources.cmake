# Sources of the pursuit layer: target_sources(tread PRIVATE src/tread/pursuit/<file>.cpp ...)
