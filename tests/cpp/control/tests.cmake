# Tests of the control layer: target_sources(tread_tests PRIVATE tests/cpp/control/<file>_test.cpp ...)
