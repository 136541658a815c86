// location.cpp — checking a destination, and finding what killed runs left (location.hpp).
#include "bicopter/output/location.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

#include "detail.hpp"

namespace bicopter::output {

namespace fs = std::filesystem;

std::string safe_component(std::string_view name) {
  std::string s;
  for (char c : name.substr(0, 100)) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || (c == '.' && !s.empty());
    s += ok ? c : '_';
  }
  return s.empty() ? "_" : s;
}

namespace detail {

namespace {

bool is_marker_file(const std::string& dir) {
  struct stat st {};
  return lstat((dir + "/" + kMarkerName).c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool is_empty_directory(const std::string& dir) {
  DIR* d = opendir(dir.c_str());
  if (d == nullptr) return false;
  bool empty = true;
  while (const dirent* e = readdir(d)) {
    if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) {
      empty = false;
      break;
    }
  }
  closedir(d);
  return empty;
}

// A temporary whose owner died: flock() succeeds because no live process holds it.
bool unlocked(const std::string& path, bool directory) {
  const int fd =
      open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
  if (fd < 0) return false;
  const bool free = flock(fd, LOCK_EX | LOCK_NB) == 0;
  close(fd);
  return free;
}

}  // namespace

Place place_of(const std::string& destination) {
  if (destination.empty()) throw LocationError("\"\"", "an output needs a name");
  std::string d = destination;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  const fs::path rel(d);
  const std::string last = rel.filename().string();
  if (d == "/" || last == "." || last == "..") {
    throw LocationError(destination,
                        "cannot be an output: it names the root, the current directory or a "
                        "parent; give the output its own name, e.g. runs/my_run");
  }
  const fs::path abs = fs::absolute(rel);
  return {abs.string(), abs.parent_path().string(), last};
}

Found examine(const std::string& path) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return Found::Nothing;
    if (errno == ENOTDIR) throw LocationError(path, "part of this path is not a directory");
    throw LocationError(path, std::string("cannot be examined: ") + std::strerror(errno));
  }
  if (S_ISLNK(st.st_mode)) return Found::Symlink;
  if (S_ISREG(st.st_mode)) return Found::RegularFile;
  if (!S_ISDIR(st.st_mode)) return Found::Other;
  if (is_marker_file(path)) return Found::Ours;
  return is_empty_directory(path) ? Found::Empty : Found::Foreign;
}

void check_directory_destination(const Place& p) {
  switch (examine(p.path)) {
    case Found::Nothing:
    case Found::Ours:
    case Found::Empty: return;
    case Found::Foreign:
      throw LocationError(p.path, std::string("is a directory bicopter did not write (it has no ") +
                                      kMarkerName +
                                      "); nothing was changed: remove it or choose another "
                                      "output");
    case Found::RegularFile:
      throw LocationError(p.path, "is a file; an output directory never replaces it");
    case Found::Symlink:
      throw LocationError(p.path, "is a symbolic link; outputs never replace or follow one");
    case Found::Other:
      throw LocationError(p.path,
                          "is not a directory (a device, FIFO or socket); it is never replaced");
  }
}

void check_file_destination(const Place& p) {
  switch (examine(p.path)) {
    case Found::Nothing:
    case Found::RegularFile: return;
    case Found::Ours:
    case Found::Empty:
    case Found::Foreign:
      throw LocationError(p.path, "is a directory; a file output never replaces it");
    case Found::Symlink:
      throw LocationError(p.path, "is a symbolic link; outputs never replace or follow one");
    case Found::Other:
      throw LocationError(p.path,
                          "is not a regular file (a device, FIFO or socket); it is never "
                          "replaced");
  }
}

void make_parent(const Place& p) {
  std::error_code ec;
  fs::create_directories(p.parent, ec);
  if (ec) throw LocationError(p.parent, "cannot create the output's directory: " + ec.message());
  if (access(p.parent.c_str(), W_OK | X_OK) != 0)
    throw LocationError(p.parent, std::string("cannot write here: ") + std::strerror(errno));
}

std::string temporary_prefix(const Place& p) { return "." + p.name + ".bicopter-tmp-"; }

std::string temporary_name(const Place& p) {
  return p.parent + "/" + temporary_prefix(p) + random_suffix();
}

Place prepare(const std::string& destination, Kind kind) {
  const Place p = place_of(destination);
  if (kind == Kind::Directory) {
    check_directory_destination(p);
  } else {
    check_file_destination(p);
  }
  make_parent(p);
  remove_stale_temporaries(p);
  return p;
}

std::string random_suffix() {
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device rd;
  std::string s;
  for (int i = 0; i < 12; ++i) s += kChars[rd() % (sizeof kChars - 1)];
  return s;
}

void remove_stale_temporaries(const Place& p) {
  const std::string prefix = temporary_prefix(p);
  DIR* d = opendir(p.parent.c_str());
  if (d == nullptr) return;
  std::vector<std::string> stale;
  while (const dirent* e = readdir(d)) {
    if (std::strncmp(e->d_name, prefix.c_str(), prefix.size()) != 0) continue;
    const std::string path = p.parent + "/" + e->d_name;
    struct stat st {};
    if (lstat(path.c_str(), &st) != 0 || st.st_uid != geteuid()) continue;
    const bool dir = S_ISDIR(st.st_mode);
    if (!dir && !S_ISREG(st.st_mode)) continue;
    if (dir && !is_marker_file(path) && !is_empty_directory(path)) continue;
    if (unlocked(path, dir)) stale.push_back(path);
  }
  closedir(d);
  for (const std::string& s : stale) discard(s);
}

void discard(const std::string& path) noexcept {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) return;
  if (!S_ISDIR(st.st_mode)) {
    unlink(path.c_str());
    return;
  }
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(path, ec)) {
    if (e.path().filename() != kMarkerName) fs::remove_all(e.path(), ec);
  }
  unlink((path + "/" + kMarkerName).c_str());
  rmdir(path.c_str());
}

}  // namespace detail

}  // namespace bicopter::output
