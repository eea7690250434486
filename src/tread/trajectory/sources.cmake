# Sources of the trajectory layer: target_sources(tread PRIVATE src/tread/trajectory/<file>.cpp ...)
