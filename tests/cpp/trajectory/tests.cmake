# Tests of the trajectory layer: target_sources(tread_tests PRIVATE tests/cpp/trajectory/<file>_test.cpp ...)
