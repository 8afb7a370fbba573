#include "inertc/report/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <streambuf>
#include <system_error>

namespace inertc {

namespace {

namespace fs = std::filesystem;

std::string system_words(int error) {
  return std::strerror(error);
}

// Writes all of `text` to `fd`, retrying short writes and interrupted ones; errno on failure.
int write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

// A stream onto a descriptor, so that a file is written as its text is produced: every write
// checked (write_all), the first error kept, and nothing written after it.
class DescriptorBuffer final : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  [[nodiscard]] int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    if (error_ == 0) error_ = write_all(fd_, {pbase(), static_cast<std::size_t>(pptr() - pbase())});
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

// What `write` writes, onto `fd`; errno on failure.
int write_through(int fd, const OutputWriter& write) {
  DescriptorBuffer buffer(fd);
  std::ostream out(&buffer);
  write(out);
  out.flush();
  if (buffer.error() != 0) return buffer.error();
  return out ? 0 : EIO;
}

// The permissions a new file gets from the umask (mkstemp makes its file 0600).
mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return static_cast<mode_t>(0666 & ~mask);
}

std::optional<std::string> write_in_place(const std::string& path, const OutputWriter& write) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return system_words(errno);
  int error = 0;
  try {
    error = write_through(fd, write);
  } catch (...) {
    ::close(fd);
    throw;
  }
  // close() reports a deferred write error (NFS, some devices): it is checked too.
  const int closed = ::close(fd) == 0 ? 0 : errno;
  if (error != 0) return system_words(error);
  if (closed != 0) return system_words(closed);
  return std::nullopt;
}

// Whether a new file can be made in `directory`: made (exclusively, under a temporary name) and
// removed at once.
std::optional<std::string> directory_takes_files(const fs::path& directory) {
  std::string name = (directory / ".inertc-probe-XXXXXX").string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return system_words(errno);
  ::close(fd);
  ::unlink(name.c_str());
  return std::nullopt;
}

}  // namespace

std::optional<std::string> output_file_problem(const std::string& path) {
  if (path.empty()) return "no file name";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "it is a directory";
  if (fs::exists(path, ec)) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return system_words(errno);
    ::close(fd);
    return std::nullopt;
  }
  fs::path directory = fs::path(path).parent_path();
  if (directory.empty()) directory = ".";
  if (!fs::is_directory(directory, ec))
    return fs::exists(directory, ec) ? system_words(ENOTDIR) : system_words(ENOENT);
  return directory_takes_files(directory);
}

std::optional<std::string> output_directory_problem(const std::string& path) {
  if (path.empty()) return "no directory name";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return directory_takes_files(path);
  if (fs::exists(path, ec)) return system_words(ENOTDIR);
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    return fs::exists(parent, ec) ? system_words(ENOTDIR) : system_words(ENOENT);
  return directory_takes_files(parent);
}

std::optional<std::string> write_output_file(const std::string& path, std::string_view text) {
  return write_output_file(path, [text](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

std::optional<std::string> write_output_file(const std::string& path, const OutputWriter& write) {
  if (path.empty()) return "no file name";
  std::error_code ec;
  // Follow a link, so that the file it names is replaced and the link stays a link.
  fs::path target = fs::path(path);
  if (fs::is_symlink(target, ec)) {
    const fs::path resolved = fs::weakly_canonical(target, ec);
    if (!ec) target = resolved;
  }
  // /dev/stdout and its kin are links to whatever the descriptor is, often a regular file:
  // that file is written through the name as given, never renamed over.
  const bool device_name = path.starts_with("/dev/") || path.starts_with("/proc/");
  struct stat st {};
  if (device_name || (::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode))) {
    if (device_name) return write_in_place(path, write);
    if (S_ISDIR(st.st_mode)) return system_words(EISDIR);
    return write_in_place(target.string(), write);
  }
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // Hidden, beside the target (rename is atomic within one file system only).
  std::string name = ".";
  name += target.filename().string();
  name += ".inertc-XXXXXX";
  std::string temporary = (directory / name).string();
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) {
    const int refused = errno;  // before access() may change it
    // A file one may write in a directory one may not: written in place, as before.
    if ((refused == EACCES || refused == EPERM) && ::access(target.c_str(), W_OK) == 0)
      return write_in_place(target.string(), write);
    return system_words(refused);
  }
  int error = 0;
  try {
    error = write_through(fd, write);
  } catch (...) {
    // A writer that fails half way leaves no part of its file behind.
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  if (error == 0 && ::fchmod(fd, new_file_mode()) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(temporary.c_str(), target.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    return system_words(error);
  }
  return std::nullopt;
}

namespace {

// The same regular file: by device and inode when both exist. Devices and pipes are not
// replaced by a write (/dev/null may take two outputs), so only regular files can clash.
bool same_existing_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return S_ISREG(sa.st_mode) && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

// Two outputs are one file: the same inode, or (not yet existing) the same resolved path.
bool same_output(const std::string& a, const std::string& b) {
  if (exists(a) || exists(b)) return same_existing_file(a, b);
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ea), ea);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, eb), eb);
  return !ea && !eb ? ca == cb : a == b;
}

std::string clash(const NamedFile& a, const NamedFile& b, std::string_view what) {
  std::string words = a.option + " \"" + a.path + "\" and " + b.option + " \"" + b.path + "\"";
  return words + " are the same file: " + std::string(what);
}

}  // namespace

std::optional<std::string> file_clash(const std::vector<NamedFile>& inputs,
                                      const std::vector<NamedFile>& outputs) {
  for (const NamedFile& out : outputs)
    for (const NamedFile& in : inputs)
      if (same_existing_file(out.path, in.path))
        return clash(out, in, "an output would replace an input; give another file name");
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (same_output(outputs[i].path, outputs[j].path))
        return clash(outputs[i], outputs[j], "the second output would replace the first");
  return std::nullopt;
}

}  // namespace inertc
