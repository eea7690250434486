# Tests of the follow layer: target_sources(tread_tests PRIVATE tests/cpp/follow/<file>_test.cpp ...)
