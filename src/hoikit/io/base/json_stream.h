// Reading a large JSON file made of lists of many small elements (a benchmark's
// frames: FreiHAND's pred.json holds 20,137 frames of 21 + 778 points in 1.0 GB)
// without holding the file or a parsed tree of it. The text is read in blocks; a small
// scanner follows the lists' brackets and commas (and skips strings), and each element
// is parsed on its own with simdjson's On-Demand API (libsimdjson-dev), whose numbers
// are correctly rounded like strtod, so the values are those any exact parser reads.
//
// Memory: one block of text (4 MiB, grown only to hold a larger element) and the
// parser's index of one element; the caller keeps only what it converts.
// Measured on 20,137 FreiHAND frames (bench/eval_hand_json_bench.py): see the note at
// the top of that script.
//
// Errors are Error(kBadInput) at {file, 0, key path} where the key path names the
// element ("[1][20136]" = the 20,137th frame of pred.json's vertex list, "[5][3]" = its
// fourth point): malformed JSON ("not valid JSON: ..."), a number JSON's double cannot
// hold (1e999), a wrong type, a truncated file. A missing file is Error(kBadInput), an
// unreadable one Error(kIo) (core/input_file.h).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {

class JsonListStream {
 public:
  // Opens `path`; `what` starts the message when it cannot be opened.
  explicit JsonListStream(const std::string& path,
                          const std::string& what = "cannot open the file");
  ~JsonListStream();
  JsonListStream(const JsonListStream&) = delete;
  JsonListStream& operator=(const JsonListStream&) = delete;

  // At a value (the top level, or the element NextElement() moved to): when it is a
  // list, enters it and returns true; otherwise returns false and consumes nothing.
  // At the top level, a file of only white space is Error "the file is empty".
  bool EnterList();

  // In an entered list: true when there is a next element (the stream is then at it),
  // false at the list's end (the list is left). `where` names the list in errors.
  bool NextElement(const ErrorLocation& where);

  // The element the stream is at, read as a list of [x, y, z]: null and Python's NaN,
  // Infinity and -Infinity are read as NaN. Errors: "expected a list of [x, y, z]" at
  // `where`, "expected [x, y, z]" or "expected a number" at `where` + "[i]".
  Eigen::Matrix3Xd Points(const ErrorLocation& where);

  // Throws unless only white space follows the top-level value.
  void ExpectEnd();

  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Python's json module writes NaN, Infinity and -Infinity, which JSON does not allow;
// for text known to hold no strings with those letters, turns each into null.
void ReplacePythonNonFiniteTokens(std::string* text);

}  // namespace hoikit
