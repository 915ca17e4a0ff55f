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

#include <string>
#include <string_view>

namespace stiffis::hostio {

/// Replace (or create) `path` with `contents` atomically, as described above. On failure
/// returns false with `error` set to the reason without the path, e.g. "is a symbolic link
/// (not followed; give the target's path)", "No space left on device".
[[nodiscard]] bool replace_file(const std::string& path, std::string_view contents,
                                std::string& error);

}  // namespace stiffis::hostio
