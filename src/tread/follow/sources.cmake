# Sources of the follow layer: target_sources(tread PRIVATE src/tread/follow/<file>.cpp ...)
