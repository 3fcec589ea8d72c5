#pragma once
// Output files. Every file is written atomically: to "<path>.partial" first,
// then flushed, fsync'ed and renamed over <path> by commit(). A run that dies
// leaves its .partial behind (never lost); a reader never sees half a file
// under the final name.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granref/core/system.hpp"

namespace granref {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  // Resume: reopen "<path>.partial" left by an interrupted run, cut it back to
  // the first `keep_bytes` bytes (what a checkpoint recorded) and append.
  // Throws if the .partial is missing or shorter than keep_bytes.
  AtomicFile(std::string path, std::uint64_t keep_bytes);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // without commit(): flushes and keeps the .partial
  std::ostream& out() { return out_; }
  void commit();
  const std::string& path() const { return path_; }
  std::uint64_t bytes();  // flushes; bytes in the file so far (for a checkpoint)

 private:
  std::string path_, partial_;
  std::ofstream out_;
  bool committed_ = false;
};

// Particle i's velocity in the state, as every output writes it: its own, or
// for a member of the top plate the plate's (VX, 0, VZ) (a member's own entry
// holds the half-step velocity of the last force evaluation: sync_top_plate).
inline Velocity state_velocity(const System& s, std::size_t i) {
  if (s.top.present && i >= s.top.begin && i < s.top.end) return {s.top.VX, 0.0, s.top.VZ};
  return {s.p.vx[i], s.p.vy[i], s.p.vz[i]};
}

void write_file_atomic(const std::string& path, const std::string& content);
void write_json_atomic(const std::string& path, const nlohmann::json& j);

// TSV with a '#' header: comment lines, then "# col1<TAB>col2...", then rows.
// Numbers use the shortest representation that reads back to the same double.
class TsvWriter {
 public:
  TsvWriter(const std::string& path, const std::vector<std::string>& comments,
            const std::vector<std::string>& columns);
  // Resume after a checkpoint (see AtomicFile); the header is already there.
  TsvWriter(const std::string& path, std::size_t n_columns, std::uint64_t keep_bytes)
      : file_(path, keep_bytes), n_columns_(n_columns) {}
  void row(const std::vector<double>& values);
  void flush() { file_.out().flush(); }
  std::uint64_t bytes() { return file_.bytes(); }
  void commit() { file_.commit(); }
  const std::string& path() const { return file_.path(); }

 private:
  AtomicFile file_;
  std::size_t n_columns_;
};

// LAMMPS text dump, one frame per call:
// ITEM: ATOMS id type x y z vx vy vz radius omegax omegay omegaz (type 1 grain,
// 2 bottom plate, 3 top plate; x, y wrapped into the box; z bounds are the particles' extent).
class LammpsDumpWriter {
 public:
  explicit LammpsDumpWriter(const std::string& path) : file_(path) {}
  LammpsDumpWriter(const std::string& path, std::uint64_t keep_bytes) : file_(path, keep_bytes) {}
  void frame(const System& s);
  void commit() { file_.commit(); }
  std::uint64_t bytes() { return file_.bytes(); }

 private:
  AtomicFile file_;
};

// One frame of a state's forces, LAMMPS-dump style (what `granref forces`
// writes and the exported deck's dump.forces holds, for comparing codes force
// by force): ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz,
// 17 significant digits (the stream's precision), x and y wrapped into the box.
void write_forces_frame(std::ostream& o, const System& s);

// VTK XML unstructured grid of points (ParaView, OVITO): one .vtu per frame,
// written atomically, plus a .pvd collection listing every frame with its
// time, rewritten atomically after each frame. Point data: radius, velocity,
// omega, body (0 grain, 1 bottom plate, 2 top plate), and an optional per-particle
// integer field (e.g. rattler = 1).
class VtuSeriesWriter {
 public:
  explicit VtuSeriesWriter(std::string stem) : stem_(std::move(stem)), pvd_(stem_ + ".pvd") {}
  // Resume: the frames already written (from a checkpoint), kept in the .pvd.
  VtuSeriesWriter(std::string stem, std::vector<std::pair<double, std::string>> frames)
      : stem_(std::move(stem)), pvd_(stem_ + ".pvd"), frames_(std::move(frames)) {}
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }
  std::string frame(const System& s, double time, const std::vector<int>* flag = nullptr,
                    const char* flag_name = "flag");
  const std::string& pvd_path() const { return pvd_; }

 private:
  std::string stem_, pvd_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace granref
