// Provenance of every result the harness writes: project revision, command
// line, input hashes, host.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>

#include <string>
#include <string_view>
#include <vector>

namespace randcuts {

class Registry;
class OptionValues;

using Json = nlohmann::ordered_json;

std::string git_revision();   // recorded at build time ("unknown" outside git)
std::string version_string(); // project version
std::string utc_timestamp();  // "2026-12-13T05:00:00Z"

std::string sha256_hex(const std::string& data);
std::string sha256_file(const std::string& path);  // throws IoError

// {"tool", "version", "git_revision", "command_line", "started_utc", "host"}
Json provenance_json(const std::vector<std::string>& command_line);
// The same plus "plugins": [{"path", "sha256", "methods"}] when `registry` loaded any.
Json provenance_json(const std::vector<std::string>& command_line, const Registry& registry);

// {"name": method, "options": {key: value, ...}} (every option, defaults resolved).
Json method_json(const OptionValues& values);

// Writes `content` to `path` through a hidden temporary file beside it
// (".<name>.tmp.<pid>.<n>") and a rename, so a crash or interruption never
// leaves a half-written file behind; temporaries of killed processes are
// removed by the next write of that file. An existing device, pipe
// or socket (/dev/stdout, /dev/full) is written into, never replaced.
// IoError naming `path` and the system's reason (e.g. "No space left on
// device") when it cannot be written.
void write_file_atomic(const std::string& path, const std::string& content);

// The one writer that is not atomic, for checkpoint journals: appends to
// `path` (created if missing) after cutting it to `keep_bytes` (a torn tail
// the reader dropped). Each record a journal appends carries its own
// checksum, so what a kill leaves half-written is recognized and dropped.
// Holds an exclusive lock on the file while open: IoError if another process
// holds it (the same command started twice on one output).
class AppendOnlyFile {
 public:
  AppendOnlyFile(const std::string& path, uint64_t keep_bytes);
  ~AppendOnlyFile();
  AppendOnlyFile(const AppendOnlyFile&) = delete;
  AppendOnlyFile& operator=(const AppendOnlyFile&) = delete;
  // One write(2) per call: once it returns the data survives the process.
  void append(std::string_view data);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};
void write_json_file(const std::string& path, const Json& json);

// True when `path` holds a JSON object whose string `field` equals `value`
// (how resumable commands recognise a finished result); false when the file
// is missing, unreadable or different.
bool json_file_has(const std::string& path, const std::string& field, const std::string& value);
// The same on file content (false for anything that is not such an object).
bool json_text_has(std::string_view text, const std::string& field, const std::string& value);

// Creates the parent directory of `path` if needed.
void ensure_parent_directory(const std::string& path);
// Creates `dir` if needed and checks a file can be created in it (IoError
// naming the folder otherwise): long commands call it before any work.
void ensure_writable_directory(const std::string& dir);
// The same for the folder `path` is written into; no-op for "" and devices.
void ensure_writable_parent(const std::string& path);

}  // namespace randcuts
