// Writing a file so that whoever reads it — a later run, `afford bag info`, a script — sees the
// old file or the whole new one, never a prefix: the text goes to a temporary name in the same
// folder (same file system, so the rename is atomic), is fsync'ed, and is renamed over the final
// name; the folder is fsync'ed so the rename survives a power cut. On any failure (full disk,
// read-only or missing folder) the temporary is removed and FileWriteError names the final path
// and the system's reason; the final name keeps whatever it held before.
#pragma once

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace afford::files {

class FileWriteError : public std::runtime_error {
 public:
  FileWriteError(std::filesystem::path file, std::string reason);
  const std::filesystem::path& file() const { return file_; }
  const std::string& reason() const { return reason_; }  // e.g. "No space left on device"

 private:
  std::filesystem::path file_;
  std::string reason_;
};

// The temporary a write of `file` uses: ".<name>.tmp.<pid>" beside it (hidden, and never the
// name of a result, so nothing that lists the folder mistakes it for one).
std::filesystem::path temporary_name(const std::filesystem::path& file);

void write_file_atomically(const std::filesystem::path& file, std::string_view contents);

// For writers that need a file name of their own (libmatio, sqlite): they write `temporary`
// (temporary_name(file)), close it, and this fsyncs it, renames it over `file` and fsyncs the
// folder. FileWriteError (naming `file`) on failure, the temporary then removed.
void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& file);

// For writers that stream their text: write to stream(), then commit(). Destroyed without a
// commit (an exception on the way), it writes nothing.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path file) : file_(std::move(file)) {}
  std::ostream& stream() { return text_; }
  void commit() { write_file_atomically(file_, text_.str()); }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::ostringstream text_;
};

}  // namespace afford::files
