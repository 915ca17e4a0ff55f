// The empty image: the board support and a main that does nothing. The report subtracts its
// flash and RAM from the test image's, so that what remains is the core's (and the test's).
int main() {
  return 0;
}
