#pragma once
// Writing a result file so that a reader finds the old file or the whole new one, never a
// part, and nothing is written through a file someone else placed: the text goes to a
// temporary PATH.tmp.XXXXXXXX created with O_CREAT | O_EXCL | O_NOFOLLOW (an existing name,
// a planted symlink included, is never opened) in PATH's directory, is fsync'ed, then renamed
// over PATH. On any failure the temporary is removed and Error(kIo, PATH, why) is thrown.
// A process killed mid-write can leave one PATH.tmp.XXXXXXXX behind (unique, so it never
// blocks or feeds a later run), never a half-written PATH. ruio_design ignores SIGXFSZ, so a
// file-size limit fails the write (EFBIG: exit 4, temporary removed) instead of killing it.
#include <string>

namespace reset_uio {

void writeFileAtomically(const std::string& path, const std::string& text);

// Error(kIo, path, why) unless writeFileAtomically(path, ...) could create its temporary now
// (the directory exists and is writable, path is no directory). A command checks every
// output path with it before its work, so that it writes all of its files or none.
void requireWritable(const std::string& path);

}  // namespace reset_uio
