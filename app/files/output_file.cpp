#include "app/files/output_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "app/files/input_error.hpp"

namespace omnicaster {

namespace {

[[noreturn]] void fail(const std::string& name, const char* what, int error) {
  throw std::runtime_error("cannot write " + name + ": " + what + ": " + std::strerror(error));
}

// SIGINT, SIGTERM and SIGHUP held (delivered when it ends) while a file is put in place: a signal
// then finds the output whole or untouched, never a temporary file left beside it.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t held;
    sigemptyset(&held);
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&held, s);
    pthread_sigmask(SIG_BLOCK, &held, &previous_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t previous_{};
};

// Names of an already open descriptor: opened as they are, never replaced.
bool names_a_descriptor(const std::string& name) {
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (name.starts_with(prefix)) return true;
  }
  return name == "/dev/stdout" || name == "/dev/stderr";
}

[[noreturn]] void refuse(const std::string& name, const std::string& why) {
  throw InputError(
      name, 0,
      "not an output: " + why + " (an output is a file, a character device, a FIFO or '-')");
}

void write_all(int fd, std::string_view bytes, const std::string& name) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(name, "writing", n < 0 ? errno : ENOSPC);
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

}  // namespace

OutputTarget resolve_output(const std::string& name) {
  if (name == "-") return {OutputKind::standard_output, name, {}};
  if (name.empty()) throw InputError("(an empty name)", 0, "an output needs a file name or '-'");
  if (names_a_descriptor(name)) return {OutputKind::stream, name, name};
  std::filesystem::path path = name;
  for (int links = 0; links < 40; ++links) {
    struct stat info {};
    if (::lstat(path.c_str(), &info) != 0) {
      if (errno == ENOENT) return {OutputKind::file, name, path};
      refuse(name, std::strerror(errno));
    }
    if (S_ISLNK(info.st_mode)) {
      std::error_code ec;
      const std::filesystem::path target = std::filesystem::read_symlink(path, ec);
      if (ec) refuse(name, "an unreadable symlink: " + ec.message());
      path = target.is_absolute() ? target : path.parent_path() / target;
      continue;
    }
    if (S_ISREG(info.st_mode)) return {OutputKind::file, name, path};
    if (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode)) return {OutputKind::stream, name, path};
    if (S_ISDIR(info.st_mode)) refuse(name, "it is a directory");
    if (S_ISBLK(info.st_mode)) refuse(name, "it is a block device");
    refuse(name, "it is a socket");
  }
  refuse(name, "a chain of more than 40 symlinks");
}

void refuse_overwriting_inputs(const std::string& output, const std::string& option,
                               std::span<const std::filesystem::path> inputs) {
  if (output.empty() || output == "-") return;
  const OutputTarget target = resolve_output(output);
  if (target.kind != OutputKind::file) return;
  for (const std::filesystem::path& input : inputs) {
    std::error_code ec;
    if (std::filesystem::equivalent(target.path, input, ec)) {
      throw InputError(option, 0,
                       "'" + output + "' is " + input.string() +
                           ", which this command reads: an output never replaces its input");
    }
  }
}

OutputFile::OutputFile(const std::string& name, std::ostream* standard_output)
    : target_(resolve_output(name)), standard_output_(standard_output) {
  switch (target_.kind) {
    case OutputKind::standard_output:
      if (standard_output_ == nullptr) {
        throw InputError(name, 0, "standard output ('-') is not an output of this command");
      }
      return;
    case OutputKind::stream:
      // written as it is: no O_CREAT (it exists), no O_TRUNC (a device has nothing to cut)
      do {
        fd_ = ::open(target_.path.c_str(), O_WRONLY | O_CLOEXEC);
      } while (fd_ < 0 && errno == EINTR);
      if (fd_ < 0) fail(name, "opening", errno);
      return;
    case OutputKind::file: {
      const std::filesystem::path& path = target_.path;
      const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
      std::string temp = (dir / ("." + path.filename().string() + ".XXXXXX")).string();
      const SignalsHeld held;  // no signal between creating the file and knowing its name
      fd_ = ::mkostemp(temp.data(), O_CLOEXEC);
      if (fd_ < 0) fail(name, "creating a temporary file", errno);
      temp_ = std::move(temp);
      return;
    }
  }
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::write(std::string_view bytes) {
  if (committed_) throw std::logic_error("OutputFile::write after commit");
  if (target_.kind == OutputKind::standard_output) {
    standard_output_->write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!*standard_output_) fail("standard output", "writing", errno != 0 ? errno : EIO);
    return;
  }
  write_all(fd_, bytes, target_.name);
}

void OutputFile::commit() {
  if (committed_) return;
  if (target_.kind == OutputKind::standard_output) {
    standard_output_->flush();
    if (!*standard_output_) fail("standard output", "writing", errno != 0 ? errno : EIO);
    committed_ = true;
    return;
  }
  const int fd = fd_;
  fd_ = -1;
  if (target_.kind == OutputKind::stream) {
    if (::close(fd) != 0) fail(target_.name, "closing", errno);
    committed_ = true;
    return;
  }
  const SignalsHeld held;
  // flushed to disk before the rename makes it visible
  if (::fsync(fd) != 0 || ::fchmod(fd, 0644) != 0) {
    const int error = errno;
    ::close(fd);
    fail(target_.name, "flushing", error);
  }
  if (::close(fd) != 0) fail(target_.name, "closing", errno);
  if (::rename(temp_.c_str(), target_.path.c_str()) != 0) {
    fail(target_.name, "renaming into place", errno);
  }
  temp_.clear();
  committed_ = true;
}

void write_output_file(const std::string& name, std::string_view content,
                       std::ostream* standard_output) {
  // a signal finds a file whole or untouched (a FIFO is not held: opening it waits for a reader)
  std::optional<SignalsHeld> held;
  if (resolve_output(name).kind == OutputKind::file) held.emplace();
  OutputFile file(name, standard_output);
  file.write(content);
  file.commit();
}

}  // namespace omnicaster
