// Deliberately non-portable code: the portability check must refuse this archive.
#include <cstdio>
#include <stdexcept>

int negative_sample_open(const char* path) {
  std::FILE* f = std::fopen(path, "r");
  if (f == nullptr) throw std::runtime_error("no file");
  return std::fclose(f);
}
