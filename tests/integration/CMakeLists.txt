# Integration tests: the real processes, launched from ctest (see the README).
