#include "granref/io/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>

namespace granref {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
  out_.open(partial_, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + partial_);
  out_.precision(17);
}

AtomicFile::~AtomicFile() {
  if (!committed_ && out_.is_open()) out_.flush();
}

void AtomicFile::commit() {
  if (committed_) return;
  out_.flush();
  const bool ok = bool(out_);
  out_.close();
  if (!ok) throw std::runtime_error("error while writing " + partial_);
  const int fd = ::open(partial_.c_str(), O_RDONLY);
  if (fd >= 0) { ::fsync(fd); ::close(fd); }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + partial_ + " to " + path_);
  committed_ = true;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.out() << content;
  f.commit();
}

void write_json_atomic(const std::string& path, const nlohmann::json& j) {
  write_file_atomic(path, j.dump(2) + "\n");
}

TsvWriter::TsvWriter(const std::string& path, const std::vector<std::string>& comments,
                     const std::vector<std::string>& columns)
    : file_(path), n_columns_(columns.size()) {
  for (const auto& c : comments) file_.out() << "# " << c << "\n";
  file_.out() << "# ";
  for (std::size_t k = 0; k < columns.size(); ++k) file_.out() << (k ? "\t" : "") << columns[k];
  file_.out() << "\n";
}

void TsvWriter::row(const std::vector<double>& values) {
  if (values.size() != n_columns_) throw std::logic_error("TSV row has the wrong number of columns");
  std::string line;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) line += '\t';
    line += fmt::format("{}", values[k]);
  }
  line += '\n';
  file_.out() << line;
}

void LammpsDumpWriter::frame(const System& s) {
  const Particles& p = s.p;
  double zlo = 0.0, zhi = 1.0;
  if (p.size() > 0) {
    const auto [lo, hi] = std::minmax_element(p.z.begin(), p.z.end());
    zlo = *lo - 0.5 * s.contact.d;
    zhi = *hi + 0.5 * s.contact.d;
  }
  auto& o = file_.out();
  o << "ITEM: TIMESTEP\n" << s.step << "\nITEM: NUMBER OF ATOMS\n" << p.size() << "\n";
  o << "ITEM: BOX BOUNDS pp pp ff\n"
    << fmt::format("0 {}\n0 {}\n{} {}\n", s.box.Lx, s.box.Ly, zlo, zhi);
  o << "ITEM: ATOMS id type x y z vx vy vz radius\n";
  std::string buf;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.x[i] - s.box.Lx * std::floor(p.x[i] / s.box.Lx);
    const double y = p.y[i] - s.box.Ly * std::floor(p.y[i] / s.box.Ly);
    buf += fmt::format("{} {} {} {} {} {} {} {} {}\n", i + 1, int(p.body[i]) + 1, x, y, p.z[i], p.vx[i], p.vy[i],
                       p.vz[i], 0.5 * s.contact.d);
  }
  o << buf;
}

}  // namespace granref
