# Tests of the pursuit layer: target_sources(tread_tests PRIVATE tests/cpp/pursuit/<file>_test.cpp ...)
