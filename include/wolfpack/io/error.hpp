// wolfpack/io/error.hpp — the exceptions of the dataset readers and writers.
//
// What: io::ReadError (a file that cannot be opened or a line that is not what the format says) and
// io::WriteError (a file that cannot be created or written). Both carry a stable id and the place:
// `[wolfpack.io.parse] data.csv:12: expected 7 comma-separated numbers, got 6`.
//
// Minimal use:
//   try { auto poses = io::readTum(path); } catch (const io::ReadError& e) { log(e.what()); }
//
// Invariants: what() is exactly "[" + id + "] " + where + ": " + what, so tests compare it whole.
// Ids: wolfpack.io.file (open/create/write failed), wolfpack.io.parse (malformed content),
// wolfpack.io.range (well-formed, but a value no sensor has: zero noise, a T_BS that is not rigid).
//
// WARNING
//  * `where` is the file's base name and the 1-based line number for content errors, the full path
//    for open errors (the directory is what is usually wrong there).
#pragma once

#include <stdexcept>
#include <string>

namespace wolfpack::io {

/// A dataset file could not be read; the message names the file and the line.
class ReadError : public std::runtime_error {
 public:
  ReadError(const std::string& id, const std::string& where, const std::string& what)
      : std::runtime_error("[" + id + "] " + where + ": " + what) {}
};

/// A file could not be created or written; the message names the file.
class WriteError : public std::runtime_error {
 public:
  WriteError(const std::string& id, const std::string& where, const std::string& what)
      : std::runtime_error("[" + id + "] " + where + ": " + what) {}
};

}  // namespace wolfpack::io
