# Sources of the path layer: target_sources(tread PRIVATE src/tread/path/<file>.cpp ...)
