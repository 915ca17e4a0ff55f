// The main() of every test binary. Not gtest_main: Debian's libfuzzylite.so exports the
// fuzzylite command line's own `main`, and which of two library mains a binary gets depends on
// link order. An object file's definition always wins over a shared library's.
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
