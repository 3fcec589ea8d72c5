#pragma once
// Output files. Every file is written atomically: to "<path>.partial" first,
// then flushed, fsync'ed and renamed over <path> by commit(). A run that dies
// leaves its .partial behind (never lost); a reader never sees half a file
// under the final name.
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granref/core/system.hpp"

namespace granref {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // without commit(): flushes and keeps the .partial
  std::ostream& out() { return out_; }
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, partial_;
  std::ofstream out_;
  bool committed_ = false;
};

void write_file_atomic(const std::string& path, const std::string& content);
void write_json_atomic(const std::string& path, const nlohmann::json& j);

// TSV with a '#' header: comment lines, then "# col1<TAB>col2...", then rows.
// Numbers use the shortest representation that reads back to the same double.
class TsvWriter {
 public:
  TsvWriter(const std::string& path, const std::vector<std::string>& comments,
            const std::vector<std::string>& columns);
  void row(const std::vector<double>& values);
  void flush() { file_.out().flush(); }
  void commit() { file_.commit(); }
  const std::string& path() const { return file_.path(); }

 private:
  AtomicFile file_;
  std::size_t n_columns_;
};

// LAMMPS text dump, one frame per call:
// ITEM: ATOMS id type x y z vx vy vz radius  (type 1 grain, 2 bottom plate, 3 top plate;
// x, y wrapped into the box; z bounds are the particles' extent).
class LammpsDumpWriter {
 public:
  explicit LammpsDumpWriter(const std::string& path) : file_(path) {}
  void frame(const System& s);
  void commit() { file_.commit(); }

 private:
  AtomicFile file_;
};

}  // namespace granref
