#pragma once
// Writing an output file (converted rules, figures, summaries) so that a reader never sees a
// half-written file and no other file is touched on the way:
//   - the text goes to a private temporary file in OUT's directory, created with O_EXCL by
//     mkstemp() (no fixed name another user could plant a symlink at), written, fsync()ed and
//     closed with every error checked, then rename()d over OUT;
//   - an existing OUT keeps its permission bits (and its owner, where the process may);
//   - OUT is refused, untouched, when it is a symbolic link (following it would write a file
//     the command line did not name; renaming over it would silently turn a link into a copy),
//     has more than one hard link (a rename would split it from its other names), is read-only
//     for the caller (the same for root: the mode bits are the owner's stated intent), or is
//     not a regular file (/dev/null, a directory).
// Errors carry the errno text. On failure OUT is unchanged and the temporary file is gone.

#include <cstdio>
#include <string>
#include <string_view>

namespace stiffis::hostio {

/// The same replacement, for output written as a stream (CSV tables, figures, frame
/// recordings): open() checks OUT and creates the temporary file, the caller writes to
/// stream(), and only commit() puts the file in place. Destroyed or discard()ed uncommitted,
/// the temporary file is removed and OUT is untouched. Not copyable; one thread at a time.
class ReplacementFile {
 public:
  ReplacementFile() = default;
  ~ReplacementFile() { discard(); }
  ReplacementFile(const ReplacementFile&) = delete;
  ReplacementFile& operator=(const ReplacementFile&) = delete;

  /// Checks OUT as replace_file() does and creates the temporary file. False with `error`
  /// (the reason, without the path) when OUT is refused or the directory is not writable.
  [[nodiscard]] bool open(const std::string& path, std::string& error);
  /// The temporary file's stream (nullptr unless open). Write errors surface in commit().
  [[nodiscard]] std::FILE* stream() const { return stream_; }
  /// Flushes, fsync()s and closes the stream, then renames it over OUT. False with `error`
  /// when any write or step failed; OUT is then unchanged and the temporary file gone.
  [[nodiscard]] bool commit(std::string& error);
  /// Removes the temporary file unwritten to OUT (idempotent).
  void discard();

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* stream_ = nullptr;
};

/// Replace (or create) `path` with `contents` atomically, as described above. On failure
/// returns false with `error` set to the reason without the path, e.g. "is a symbolic link
/// (not followed; give the target's path)", "No space left on device".
[[nodiscard]] bool replace_file(const std::string& path, std::string_view contents,
                                std::string& error);

}  // namespace stiffis::hostio
