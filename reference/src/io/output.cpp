#include "granref/io/output.hpp"
#include "granref/core/errors.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

namespace granref {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
  out_.open(partial_, std::ios::out | std::ios::trunc);
  if (!out_) throw IoError("cannot write " + partial_ + ": " + std::strerror(errno));
  out_.precision(17);
}

AtomicFile::AtomicFile(std::string path, std::uint64_t keep_bytes)
    : path_(std::move(path)), partial_(path_ + ".partial") {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto size = fs::file_size(partial_, ec);
  if (ec) throw IoError("cannot resume " + path_ + ": " + partial_ + " is missing (" + ec.message() + ")");
  if (size < keep_bytes)
    throw IoError(fmt::format("cannot resume {}: {} holds {} bytes, the checkpoint recorded {}", path_,
                                         partial_, size, keep_bytes));
  fs::resize_file(partial_, keep_bytes);
  out_.open(partial_, std::ios::out | std::ios::app);
  if (!out_) throw IoError("cannot append to " + partial_ + ": " + std::strerror(errno));
  out_.precision(17);
}

std::uint64_t AtomicFile::bytes() {
  out_.flush();
  return std::uint64_t(out_.tellp());
}

AtomicFile::~AtomicFile() {
  if (!committed_ && out_.is_open()) out_.flush();
}

void AtomicFile::commit() {
  if (committed_) return;
  out_.flush();
  const bool ok = bool(out_);
  out_.close();
  if (!ok) throw IoError("error while writing " + partial_);
  const int fd = ::open(partial_.c_str(), O_RDONLY);
  if (fd >= 0) { ::fsync(fd); ::close(fd); }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0)
    throw IoError("cannot rename " + partial_ + " to " + path_);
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
  const Box& b = s.box;
  if (b.periodic_z()) { zlo = b.zlo; zhi = b.zlo + b.Lz; }
  o << (b.periodic_z() ? "ITEM: BOX BOUNDS pp pp pp\n" : "ITEM: BOX BOUNDS pp pp ff\n")
    << fmt::format("{} {}\n{} {}\n{} {}\n", b.xlo, b.xlo + b.Lx, b.ylo, b.ylo + b.Ly, zlo, zhi);
  o << "ITEM: ATOMS id type x y z vx vy vz radius omegax omegay omegaz\n";
  std::string buf;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = s.box.wrap(p.x[i], 0), y = s.box.wrap(p.y[i], 1), z = s.box.wrap(p.z[i], 2);
    const Velocity v = state_velocity(s, i);
    buf += fmt::format("{} {} {} {} {} {} {} {} {} {} {} {}\n", particle_id(s, i), int(p.body[i]) + 1, x, y, z, v.x, v.y, v.z,
                       0.5 * s.contact.d, p.wx[i], p.wy[i], p.wz[i]);
  }
  o << buf;
}

void write_forces_frame(std::ostream& o, const System& s) {
  const Particles& p = s.p;
  o << "ITEM: TIMESTEP\n" << s.step << "\nITEM: NUMBER OF ATOMS\n" << p.size() << "\n";
  o << "ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz\n";
  std::string buf;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = s.box.wrap(p.x[i], 0), y = s.box.wrap(p.y[i], 1), z = s.box.wrap(p.z[i], 2);
    const Velocity v = state_velocity(s, i);
    buf += fmt::format("{} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {}\n", particle_id(s, i), int(p.body[i]) + 1, x, y, z,
                       v.x, v.y, v.z, p.wx[i], p.wy[i], p.wz[i], p.fx[i], p.fy[i], p.fz[i], p.tx[i], p.ty[i], p.tz[i]);
  }
  o << buf;
}

std::string VtuSeriesWriter::frame(const System& s, double time, const std::vector<int>* flag, const char* flag_name) {
  namespace fs = std::filesystem;
  const Particles& p = s.p;
  const std::string path = fmt::format("{}.{:06d}.vtu", stem_, frames_.size());
  std::string o;
  o += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  o += fmt::format("<UnstructuredGrid>\n<Piece NumberOfPoints=\"{}\" NumberOfCells=\"0\">\n", p.size());
  o += "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  o += "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < p.size(); ++i) o += fmt::format("{}\n", 0.5 * s.contact.d);
  o += "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Velocity v = state_velocity(s, i);
    o += fmt::format("{} {} {}\n", v.x, v.y, v.z);
  }
  o += "</DataArray>\n<DataArray type=\"Float64\" Name=\"omega\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < p.size(); ++i) o += fmt::format("{} {} {}\n", p.wx[i], p.wy[i], p.wz[i]);
  o += "</DataArray>\n<DataArray type=\"Int32\" Name=\"body\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < p.size(); ++i) o += fmt::format("{}\n", int(p.body[i]));
  o += "</DataArray>\n";
  if (flag) {
    o += fmt::format("<DataArray type=\"Int32\" Name=\"{}\" format=\"ascii\">\n", flag_name);
    for (std::size_t i = 0; i < p.size(); ++i) o += fmt::format("{}\n", i < flag->size() ? (*flag)[i] : 0);
    o += "</DataArray>\n";
  }
  o += "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = s.box.wrap(p.x[i], 0), y = s.box.wrap(p.y[i], 1), z = s.box.wrap(p.z[i], 2);
    o += fmt::format("{} {} {}\n", x, y, z);
  }
  o += "</DataArray>\n</Points>\n<Cells>\n";
  o += "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\"></DataArray>\n";
  o += "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\"></DataArray>\n";
  o += "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\"></DataArray>\n";
  o += "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomic(path, o);
  frames_.emplace_back(time, fs::path(path).filename().string());

  std::string c = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto& [t, file] : frames_) c += fmt::format("<DataSet timestep=\"{}\" part=\"0\" file=\"{}\"/>\n", t, file);
  c += "</Collection>\n</VTKFile>\n";
  write_file_atomic(pvd_, c);
  return path;
}

}  // namespace granref
