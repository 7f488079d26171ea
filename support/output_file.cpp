#include "support/output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include "support/diagnostic.hpp"

namespace sc {
namespace {

[[noreturn]] void fail(const std::string& path, int error) {
  throw Error(fmt::format("{}: cannot write: {}", path, std::strerror(error)));
}

// All of `text` to `fd`; the errno of the failure, 0 on success.
int write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return EIO;
    text.remove_prefix(static_cast<size_t>(n));
  }
  return 0;
}

// Ctrl-C (or a TERM from a supervisor) between creating a temporary file and renaming it
// would leave the temporary behind: such signals wait until the files are in place.
class SignalsDeferred {
 public:
  SignalsDeferred() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsDeferred() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalsDeferred(const SignalsDeferred&) = delete;
  SignalsDeferred& operator=(const SignalsDeferred&) = delete;

 private:
  sigset_t old_{};
};

// One file on its way: where it goes and, for a regular file, the complete temporary.
struct Pending {
  std::string path;    // as the user named it, for messages
  std::string target;  // what is renamed over: the file itself, not a symbolic link to it
  std::string temporary;
};

void write_in_place(const std::string& path, std::string_view text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, errno);
  const int error = write_all(fd, text);
  const int closed = ::close(fd) == 0 ? 0 : errno;
  if (error != 0 || closed != 0) fail(path, error != 0 ? error : closed);
}

// Writes `text` next to the target and returns the temporary's name, or writes a device
// in place and returns an empty name.
Pending write_temporary(const std::string& path, std::string_view text) {
  if (path.empty()) throw Error("expected a file path but found ''");
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) fail(path, EISDIR);
  if (exists && !S_ISREG(st.st_mode)) {
    write_in_place(path, text);
    return {path, "", ""};
  }
  std::string target = path;
  if (exists) {  // through a symbolic link: replace the file it names
    char resolved[PATH_MAX];
    if (::realpath(path.c_str(), resolved) == nullptr) fail(path, errno);
    target = resolved;
  }
  const size_t slash = target.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : target.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? target : target.substr(slash + 1);
  static unsigned counter = 0;
  std::string temporary;
  int fd = -1;
  while (fd < 0) {
    temporary = fmt::format("{}.{}.{}-{}.tmp", dir, name, ::getpid(), counter++);
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) fail(path, errno);
  }
  int error = write_all(fd, text);
  if (error == 0 && exists && ::fchmod(fd, st.st_mode & 07777) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    fail(path, error);
  }
  return {path, target, temporary};
}

void discard(const std::vector<Pending>& pending) {
  for (const auto& p : pending)
    if (!p.temporary.empty()) ::unlink(p.temporary.c_str());
}

}  // namespace

void write_files(const std::vector<std::pair<std::string, std::string_view>>& files) {
  const SignalsDeferred deferred;
  std::vector<Pending> pending;
  try {
    for (const auto& [path, text] : files) pending.push_back(write_temporary(path, text));
  } catch (...) {
    discard(pending);
    throw;
  }
  for (size_t i = 0; i < pending.size(); ++i) {
    const Pending& p = pending[i];
    if (p.temporary.empty() || ::rename(p.temporary.c_str(), p.target.c_str()) == 0) continue;
    const int error = errno;
    discard({pending.begin() + static_cast<std::ptrdiff_t>(i), pending.end()});
    fail(p.path, error);
  }
}

void write_file(const std::string& path, std::string_view text) { write_files({{path, text}}); }

}  // namespace sc
