// The translation unit that builds the tests' precompiled header (tests/CMakeLists.txt,
// stiffis_test_pch); every test binary reuses that header, none links this object.
