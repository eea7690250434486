# Sources of the odometry layer: target_sources(tread PRIVATE src/tread/odometry/<file>.cpp ...)
