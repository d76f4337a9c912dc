#include "image/atomic_file.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "util/error.h"
#include "util/interrupts.h"

namespace vkphong {
namespace {

[[noreturn]] void fail_write(const std::string& target, const std::string& reason) {
  fail(ErrorKind::Io, "cannot write " + target + ": " + reason);
}

// "dir/name" -> {"dir", "name"}; no slash: {".", path}.
std::pair<std::string, std::string> split_path(const std::string& path) {
  const size_t slash = path.rfind('/');
  if (slash == std::string::npos) return {".", path};
  return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

std::string real_path(const std::string& path) {
  char* r = realpath(path.c_str(), nullptr);
  if (!r) return "";
  std::string s = r;
  std::free(r);
  return s;
}

std::string join(const std::string& dir, const std::string& name) { return dir == "/" ? "/" + name : dir + "/" + name; }

// Writes all of `bytes` to `fd`; false with errno set on failure.
bool write_all(int fd, const std::vector<unsigned char>& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    done += size_t(n);
  }
  return true;
}

// A name's own identity (lstat: a symlink is itself, not what it points to).
FileIdentity identify_name(const std::string& path) {
  FileIdentity id;
  struct stat st {};
  id.resolved = path;
  if (lstat(path.c_str(), &st) != 0) return id;
  id.exists = true;
  id.dev = st.st_dev;
  id.ino = st.st_ino;
  return id;
}

// A hidden name beside `target` (".NAME.KIND.PID.N") that no file has yet.
std::string unused_name_beside(const std::string& target, const char* kind, unsigned counter) {
  const auto [dir, name] = split_path(target);
  return join(dir, "." + name + "." + kind + "." + std::to_string(getpid()) + "." + std::to_string(counter));
}

// Keeps the file at `target` under a hidden name beside it until the run's
// renames are done; "" when there is none. A hard link leaves `target` in
// place; where links are refused (no hard links on the file system, EXDEV for
// a bind mount, EPERM for chattr +i) the file is renamed aside instead, which
// fails the same way for a file that cannot be replaced at all.
std::string keep_previous(const std::string& target, int& err) {
  struct stat st {};
  err = 0;
  if (lstat(target.c_str(), &st) != 0) return "";
  for (unsigned counter = 0; counter < 1000; ++counter) {
    const std::string backup = unused_name_beside(target, "old", counter);
    if (link(target.c_str(), backup.c_str()) == 0) return backup;
    if (errno == EEXIST) continue;
    if (rename(target.c_str(), backup.c_str()) == 0) return backup;
    err = errno;
    if (err == EBUSY || err == EXDEV) err = EBUSY;  // a mount point: say so
    return "";
  }
  err = EEXIST;
  return "";
}

}  // namespace

bool FileIdentity::same_file(const FileIdentity& other) const {
  if (exists != other.exists) return false;
  if (exists) return dev == other.dev && ino == other.ino;
  return !resolved.empty() && resolved == other.resolved;
}

FileIdentity identify(const std::string& path) {
  FileIdentity id;
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    id.resolved = real_path(path);
    return id;
  }
  const auto [dir, name] = split_path(path);
  const std::string d = real_path(dir);
  if (!d.empty()) id.resolved = join(d, name);
  return id;
}

void InputSet::add(const std::filesystem::path& path) { inputs_.emplace_back(path.string(), identify(path.string())); }

void InputSet::add(const std::vector<std::filesystem::path>& paths) {
  for (const auto& p : paths) add(p);
}

const std::string* InputSet::find(const std::string& path) const {
  const FileIdentity id = identify(path);
  for (const auto& [name, input] : inputs_)
    if (id.same_file(input)) return &name;
  return nullptr;
}

struct OutputSet::Output {
  std::string path, label;  // as given; "--png a.png" for messages
  std::string target;       // regular: the resolved file the rename replaces; stream: the path to open
  bool stream = false, fifo = false;
  FileIdentity id;
  bool keep_mode = false;
  mode_t mode = 0;
  bool staged = false;
  std::string temp;  // a staged regular file's temporary
  int slot = -1;     // its interrupt-registry slot
  std::vector<unsigned char> held;  // a staged stream's bytes

  void drop_temp() {
    if (temp.empty()) return;
    unlink(temp.c_str());
    interrupts::remove_temporary(slot);
    temp.clear();
    slot = -1;
  }
};

OutputSet::OutputSet() = default;

OutputSet::~OutputSet() {
  for (auto& o : outputs_) o->drop_temp();
}

void OutputSet::add(const std::string& path, const std::string& option, Place place) {
  auto o = std::make_unique<Output>();
  o->path = path;
  o->label = option.empty() ? path : option + " " + path;
  if (path.empty()) fail(ErrorKind::Usage, (option.empty() ? std::string("output") : option) + ": empty file name");
  const auto [dir, name] = split_path(path);
  if (name.empty() || name == "." || name == "..") fail_write(path, "not a file name (a folder?)");

  struct stat st {};
  if (place == Place::Owned && lstat(path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) {
    // Ours to replace, whatever it is: the rename replaces the name itself.
    const std::string d = real_path(dir);
    if (d.empty()) fail_write(path, std::strerror(errno));
    o->target = join(d, name);
  } else if (lstat(path.c_str(), &st) == 0) {
    if (stat(path.c_str(), &st) != 0) {
      if (errno == ENOENT) fail_write(path, "a symlink to a missing file (not written through; name the file itself)");
      fail_write(path, std::strerror(errno));
    }
    if (S_ISREG(st.st_mode)) {
      o->target = real_path(path);
      if (o->target.empty()) fail_write(path, std::strerror(errno));
      o->keep_mode = true;
      o->mode = st.st_mode & 07777;
    } else if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      o->stream = true;
      o->fifo = S_ISFIFO(st.st_mode);
      o->target = path;
    } else if (S_ISDIR(st.st_mode)) {
      fail_write(path, "it is a directory");
    } else if (S_ISBLK(st.st_mode)) {
      fail_write(path, "it is a block device (vkphong writes regular files, character devices and FIFOs)");
    } else {
      fail_write(path, "it is a socket or another special file");
    }
  } else if (errno == ENOENT) {
    const std::string d = real_path(dir);
    if (d.empty()) fail_write(path, "no such directory " + dir + " (" + std::strerror(errno) + ")");
    if (stat(d.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) fail_write(path, dir + " is not a directory");
    o->target = join(d, name);
  } else {
    fail_write(path, std::strerror(errno));
  }
  if (!o->stream && access(split_path(o->target).first.c_str(), W_OK) != 0)
    fail_write(path, std::strerror(errno));
  o->id = place == Place::Owned ? identify_name(o->target) : identify(path);

  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& other : outputs_)
    if (other->id.same_file(o->id))
      fail(ErrorKind::Usage, o->label + ": the same file as " + other->label + " (two outputs of one run)");
  outputs_.push_back(std::move(o));
}

void OutputSet::refuse_inputs(const InputSet& inputs) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& o : outputs_)
    if (const std::string* in = inputs.find(o->path))
      fail(ErrorKind::Usage, o->label + ": that is the input " + *in + "; refusing to overwrite it");
}

bool OutputSet::declared(const std::string& path) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& o : outputs_)
    if (o->path == path) return true;
  return false;
}

OutputSet::Output& OutputSet::find(const std::string& path) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& o : outputs_)
    if (o->path == path) return *o;
  fail(ErrorKind::Io, "cannot write " + path + ": not declared as an output (internal)");
}

void OutputSet::stage(const std::string& path, const std::vector<unsigned char>& bytes) {
  Output& o = find(path);
  if (o.stream) {
    std::lock_guard<std::mutex> lock(mutex_);
    o.held = bytes;
    o.staged = true;
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    o.drop_temp();
    o.staged = false;
  }
  // Beside the resolved file (same directory: the rename cannot cross file
  // systems, and renaming onto the resolved path keeps a symlink a symlink).
  // O_EXCL makes the name ours even if another process picks the same one.
  const auto [dir, name] = split_path(o.target);
  const std::string prefix = join(dir, "." + name + ".tmp." + std::to_string(getpid()) + ".");
  std::string temp;
  int fd = -1, slot = -1;
  {
    const interrupts::Creating creating;  // registered before a signal's last sweep
    for (unsigned counter = 0; counter < 1000 && fd < 0; ++counter) {
      temp = prefix + std::to_string(counter);
      fd = open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd < 0 && errno != EEXIST) fail_write(path, std::strerror(errno));
    }
    if (fd < 0) fail_write(path, "no free temporary file name");
    slot = interrupts::add_temporary(temp);
  }
  auto give_up = [&](int err) {
    close(fd);
    unlink(temp.c_str());
    interrupts::remove_temporary(slot);
    fail_write(path, std::strerror(err));
  };
  if (o.keep_mode) fchmod(fd, o.mode);  // best effort: the replaced file's permissions
  if (!write_all(fd, bytes)) give_up(errno);
  // fsync before the rename: otherwise a crash can leave the new name
  // pointing at an empty file on some file systems.
  if (fsync(fd) != 0 && errno != EINVAL) give_up(errno);
  if (close(fd) != 0) {
    const int err = errno;
    unlink(temp.c_str());
    interrupts::remove_temporary(slot);
    fail_write(path, std::strerror(err));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  o.temp = temp;
  o.slot = slot;
  o.staged = true;
}

void OutputSet::commit() {
  std::lock_guard<std::mutex> lock(mutex_);
  // Streams first: they cannot be taken back, so when one fails no regular
  // file has been replaced yet.
  for (auto& o : outputs_) {
    if (!o->stream || !o->staged) continue;
    const int fd = open(o->target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | (o->fifo ? O_NONBLOCK : 0));
    if (fd < 0) fail_write(o->path, errno == ENXIO && o->fifo ? "a FIFO with no reader" : std::strerror(errno));
    if (o->fifo) fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    if (!write_all(fd, o->held)) {
      const int err = errno;
      close(fd);
      fail_write(o->path, err == EPIPE ? "the reader closed the pipe (EPIPE)" : std::strerror(err));
    }
    if (close(fd) != 0) fail_write(o->path, std::strerror(errno));
    o->staged = false;
  }
  rename_all();
}

void OutputSet::rename_all() {
  const interrupts::Hold hold;  // no signal between the first rename and the last
  struct Step {
    Output* o;
    std::string backup;
    bool renamed = false;
  };
  std::vector<Step> steps;
  for (auto& o : outputs_)
    if (!o->stream && !o->temp.empty()) steps.push_back({o.get(), ""});
  const bool several = steps.size() > 1;
  // Puts every previous file back (a kept link is dropped, a file renamed
  // aside returns), removes new files, and fails naming the output and why.
  auto undo = [&](const Output& failed, int err) {
    for (Step& s : steps) {
      const char* target = s.o->target.c_str();
      struct stat st {};
      if (s.renamed && !s.backup.empty()) std::rename(s.backup.c_str(), target);
      else if (s.renamed) unlink(target);
      else if (!s.backup.empty() && lstat(target, &st) == 0) unlink(s.backup.c_str());
      else if (!s.backup.empty()) std::rename(s.backup.c_str(), target);
    }
    std::string why = std::strerror(err);
    if (err == EBUSY) why += " (a mount point, e.g. a bind-mounted file: it cannot be replaced)";
    if (err == EPERM) why += " (an immutable or append-only file?)";
    fail_write(failed.path, why + (several ? "; no output of this run was replaced" : ""));
  };
  for (Step& s : steps) {
    int err = 0;
    s.backup = keep_previous(s.o->target, err);
    if (err) undo(*s.o, err);
  }
  for (Step& s : steps) {
    if (std::rename(s.o->temp.c_str(), s.o->target.c_str()) != 0) undo(*s.o, errno);
    s.renamed = true;
  }
  for (Step& s : steps) {
    if (!s.backup.empty()) unlink(s.backup.c_str());
    interrupts::remove_temporary(s.o->slot);
    s.o->temp.clear();
    s.o->slot = -1;
    s.o->staged = false;
  }
}

void write_bytes_atomically(const std::string& target, const std::vector<unsigned char>& bytes, Place place) {
  OutputSet one;
  one.add(target, "", place);
  one.stage(target, bytes);
  one.commit();
}

}  // namespace vkphong
