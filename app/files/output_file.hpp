// Outputs as the user names them (app/README.md, Errors and outputs): a regular file, or a new
// one, appears whole or not at all (a temporary file beside it, renamed into place); a character
// device or a FIFO, or "-" for standard output, is written straight through; a symlink is
// followed to its target; anything else (a directory, a socket, a block device) is refused.
// Every write is checked.
#pragma once

#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace omnicaster {

// What an output path names, with symlinks followed.
enum class OutputKind {
  standard_output,  // "-"
  stream,           // a character device or a FIFO (or a /dev/fd, /proc/self/fd name)
  file,             // a regular file or none yet: replaced atomically
};

struct OutputTarget {
  OutputKind kind = OutputKind::file;
  std::string name;            // as given, for messages
  std::filesystem::path path;  // a file: the symlinks' final target, where the rename goes
};

// @throws InputError (exit 2) naming the path for a kind that is refused, a symlink loop or a
//   missing folder.
OutputTarget resolve_output(const std::string& name);

// @throws InputError naming `option` when `output` is one of `inputs` (the same file, by any
//   name): an output never replaces what the command reads.
void refuse_overwriting_inputs(const std::string& output, const std::string& option,
                               std::span<const std::filesystem::path> inputs);

// One output written as it goes. A file is written to a temporary file beside it and renamed into
// place by commit(); destroyed before commit(), the temporary file is removed and the target left
// as it was. SIGINT, SIGTERM and SIGHUP are held while commit() renames.
class OutputFile {
 public:
  // `standard_output` receives "-"; null refuses it (an output that cannot be a terminal's).
  // @throws InputError as resolve_output; std::runtime_error when the file cannot be created.
  explicit OutputFile(const std::string& name, std::ostream* standard_output = nullptr);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // @throws std::runtime_error (exit 1) naming the output and the system's reason.
  void write(std::string_view bytes);
  // Flushes, and for a file renames it into place. @throws std::runtime_error as write().
  void commit();

  const std::string& name() const { return target_.name; }
  OutputKind kind() const { return target_.kind; }

 private:
  OutputTarget target_;
  std::ostream* standard_output_ = nullptr;
  std::string temp_;  // the temporary file, while there is one
  int fd_ = -1;
  bool committed_ = false;
};

// `content` written to the output `name` as OutputFile does, held against signals throughout.
void write_output_file(const std::string& name, std::string_view content,
                       std::ostream* standard_output = nullptr);

}  // namespace omnicaster
