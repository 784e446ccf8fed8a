#include "afford_files/atomic_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace afford::files {

namespace fs = std::filesystem;

FileWriteError::FileWriteError(fs::path file, std::string reason)
    : std::runtime_error(file.string() + ": cannot write: " + reason),
      file_(std::move(file)),
      reason_(std::move(reason)) {}

fs::path temporary_name(const fs::path& file) {
  return file.parent_path() /
         ("." + file.filename().string() + ".tmp." + std::to_string(::getpid()));
}

namespace {

// Closes the descriptor and removes the temporary unless released (the rename took it).
struct Temporary {
  fs::path path;
  int fd = -1;
  bool keep = false;
  ~Temporary() {
    if (fd >= 0) ::close(fd);
    if (!keep) ::unlink(path.c_str());
  }
};

std::string reason(int error) { return std::strerror(error); }

// The rename is in the folder's data: fsync it too (best effort; some file systems refuse).
void sync_folder(const fs::path& file) {
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const int dfd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace

void write_file_atomically(const fs::path& file, std::string_view contents) {
  if (file.filename().empty()) throw FileWriteError(file, "not a file name");
  Temporary t{temporary_name(file)};
  t.fd = ::open(t.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (t.fd < 0) {
    const int e = errno;
    t.keep = true;  // nothing was created
    throw FileWriteError(file, reason(e));
  }
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(t.fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw FileWriteError(file, reason(errno));
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // A full disk may show only here (delayed allocation, NFS), so fsync and close are checked.
  if (::fsync(t.fd) != 0) throw FileWriteError(file, reason(errno));
  const int fd = t.fd;
  t.fd = -1;
  if (::close(fd) != 0) throw FileWriteError(file, reason(errno));
  if (::rename(t.path.c_str(), file.c_str()) != 0) throw FileWriteError(file, reason(errno));
  t.keep = true;
  sync_folder(file);
}

void commit_temporary(const fs::path& temporary, const fs::path& file) {
  Temporary t{temporary};
  t.fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (t.fd < 0) throw FileWriteError(file, "the temporary " + temporary.string() + " is gone: " + reason(errno));
  if (::fsync(t.fd) != 0) throw FileWriteError(file, reason(errno));
  if (::rename(temporary.c_str(), file.c_str()) != 0) throw FileWriteError(file, reason(errno));
  t.keep = true;
  sync_folder(file);
}

}  // namespace afford::files
