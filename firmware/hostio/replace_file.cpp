#include "hostio/replace_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace stiffis::hostio {
namespace {

std::string errno_text(const char* step) {
  return std::string(step) + ": " + std::strerror(errno);
}

// The reason an existing OUT must not be replaced, or "" when it may be.
std::string refusal(const struct stat& st) {
  if (S_ISLNK(st.st_mode)) return "is a symbolic link (not followed; give the target's path)";
  if (S_ISDIR(st.st_mode)) return "is a directory";
  if (!S_ISREG(st.st_mode)) return "is not a regular file";
  if (st.st_nlink > 1) {
    return "has " + std::to_string(st.st_nlink) +
           " hard links (replacing it would split it from the others; write to a new name)";
  }
  if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0) return "is read-only";
  return {};
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string base_name_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

mode_t new_file_mode() {
  // umask() can only be read by setting it; host programs are single-threaded when they write.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return static_cast<mode_t>(0666 & ~mask);
}

}  // namespace

bool ReplacementFile::open(const std::string& path, std::string& error) {
  discard();
  struct stat existing {};
  const bool exists = ::lstat(path.c_str(), &existing) == 0;
  if (!exists && errno != ENOENT) {
    error = std::strerror(errno);
    return false;
  }
  if (exists) {
    error = refusal(existing);
    if (!error.empty()) return false;
    if (::access(path.c_str(), W_OK) != 0) {
      error = std::strerror(errno);
      return false;
    }
  }
  // Hidden, next to OUT (rename() only works within one file system), unique per call.
  std::string temp = directory_of(path) + "/." + base_name_of(path) + ".XXXXXX";
  std::vector<char> name(temp.begin(), temp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    error = "cannot create a temporary file in " + directory_of(path) + ": " + std::strerror(errno);
    return false;
  }
  temp.assign(name.data());
  const auto fail = [&](const char* step) {
    error = errno_text(step);
    ::close(fd);
    ::unlink(temp.c_str());
    return false;
  };
  const mode_t mode = exists ? static_cast<mode_t>(existing.st_mode & 07777) : new_file_mode();
  if (::fchmod(fd, mode) != 0) return fail("fchmod");
  if (exists) {
    // Keeps the owner when root rewrites a user's file; an ordinary user may only keep the
    // group, and a refusal there is no reason to fail the write.
    (void)!::fchown(fd, existing.st_uid, existing.st_gid);
  }
  std::FILE* stream = ::fdopen(fd, "w");
  if (stream == nullptr) return fail("fdopen");
  path_ = path;
  temp_path_ = std::move(temp);
  stream_ = stream;
  return true;
}

bool ReplacementFile::commit(std::string& error) {
  if (stream_ == nullptr) {
    error = "not open";
    return false;
  }
  std::FILE* stream = stream_;
  stream_ = nullptr;
  const auto fail = [&](std::string reason) {
    ::unlink(temp_path_.c_str());
    error = std::move(reason);
    return false;
  };
  // fflush() reports the errors of the buffered writes; ferror() those already reported.
  if (std::fflush(stream) != 0 || std::ferror(stream) != 0) {
    const std::string reason = std::strerror(errno);
    std::fclose(stream);
    return fail(reason);
  }
  if (::fsync(::fileno(stream)) != 0) {
    const std::string reason = std::strerror(errno);
    std::fclose(stream);
    return fail(reason);
  }
  if (std::fclose(stream) != 0) return fail(std::strerror(errno));
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0) return fail(errno_text("rename"));
  return true;
}

void ReplacementFile::discard() {
  if (stream_ == nullptr) return;
  std::fclose(stream_);
  stream_ = nullptr;
  ::unlink(temp_path_.c_str());
}

bool replace_file(const std::string& path, std::string_view contents, std::string& error) {
  ReplacementFile out;
  if (!out.open(path, error)) return false;
  if (!contents.empty()) (void)std::fwrite(contents.data(), 1, contents.size(), out.stream());
  return out.commit(error);
}

}  // namespace stiffis::hostio
