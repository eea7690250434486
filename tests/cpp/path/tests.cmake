# Tests of the path layer: target_sources(tread_tests PRIVATE tests/cpp/path/<file>_test.cpp ...)
