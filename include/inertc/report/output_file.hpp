#pragma once
/// \file output_file.hpp
/// The one way inertc writes a file it was asked for (--json, --bluebook, --geojson, --kml,
/// --csv, the plots): whole or not at all, and never over one of its inputs.

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace inertc {

/// Writes `text` to `path`. A regular file (or one that does not exist yet) is written to a
/// temporary name in the same directory and renamed over `path` only once every byte has been
/// written and the file closed, so that a failed run (a full disk, a signal) leaves the old file
/// or none, never a truncated one; a link is followed, so the file it names is replaced and the
/// link kept. A target that is not a regular file (a device such as /dev/stdout or /dev/full, a
/// pipe) is written in place, and so is a writable file in a directory where no temporary file
/// may be made. Every write and the close are checked. Returns nothing when the
/// file is written, else why not (the system's words).
[[nodiscard]] std::optional<std::string> write_output_file(const std::string& path,
                                                           std::string_view text);

/// What writes a file's text, as it produces it, to the stream it is given.
using OutputWriter = std::function<void(std::ostream&)>;

/// The same, the text written by `write` as it is produced (the --json file of a large network,
/// never held whole), through a buffer of 64 KiB: the same temporary file, checks and rename,
/// the first failed write ending the file. An exception out of `write` removes the temporary
/// file, leaving the old one, and is passed on.
[[nodiscard]] std::optional<std::string> write_output_file(const std::string& path,
                                                           const OutputWriter& write);

/// Why `path` could not be written, found before the run makes anything to write: an existing
/// file is opened for writing (and left as it was), a new one is created in its directory as a
/// temporary file and removed again. Nothing when it can be written. (A full disk still shows only
/// when the file is written.) So that an unwritable --json costs no adjustment.
[[nodiscard]] std::optional<std::string> output_file_problem(const std::string& path);

/// The same for an output directory (--plots DIR): one that exists must take a new file, one that
/// does not must have a parent that does (the run creates it).
[[nodiscard]] std::optional<std::string> output_directory_problem(const std::string& path);

/// A file named on the command line, by the option that named it (`--json`, `DECK`).
struct NamedFile {
  std::string option;
  std::string path;
};

/// The first clash among the files of one run, in words naming both options and the path: an
/// output that is one of the inputs (the same device and inode, so that a link, a hard link or
/// `./x` counts), or two outputs that are one file (the same inode when it exists, else the
/// same path once `.`, `..` and links in it are resolved). Only regular files clash: a device
/// such as /dev/null may take any number of outputs. Nothing when there is none. Called
/// before anything is computed, so that a clash costs no input and no time.
[[nodiscard]] std::optional<std::string> file_clash(const std::vector<NamedFile>& inputs,
                                                    const std::vector<NamedFile>& outputs);

}  // namespace inertc
