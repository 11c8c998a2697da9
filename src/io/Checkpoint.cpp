#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "io/Checkpoint.h"

#include <hdf5.h>
#include <xxhash.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Files.h"
#include "core/StopSignal.h"
#include "parallel/DistributedSolvent.h"
#include "parallel/MpiWorld.h"

#ifdef CLOGSIM_HAVE_MPI
#include <mpi.h>
#include <unistd.h>
#endif

namespace clogsim {
namespace fs = std::filesystem;
namespace {

constexpr const char* kFormatName = "clogsim checkpoint";

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Hid {
 public:
  Hid(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Hid() {
    if (id_ >= 0) close_(id_);
  }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }
  /// Hands the id over (to close it by hand and see whether that failed).
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }
  void reset() {
    if (id_ >= 0) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// The library prints its error stack to stderr by default; we report one line instead.
void silenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

std::string problem(const std::string& path, const std::string& what) { return "checkpoint '" + path + "': " + what; }

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw IoError(problem(path, what)); }

void writeStringAttr(hid_t obj, const char* name, const std::string& value, const std::string& path) {
  Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, std::max<std::size_t>(1, value.size()));
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid attr(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  std::string buf = value.empty() ? std::string(1, '\0') : value;
  if (!attr.ok() || H5Awrite(attr, type, buf.data()) < 0)
    fail(path, std::string("cannot write attribute ") + name);
}

template <class T>
void writeScalarAttr(hid_t obj, const char* name, hid_t memType, T value, const std::string& path) {
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid attr(H5Acreate2(obj, name, memType, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok() || H5Awrite(attr, memType, &value) < 0)
    fail(path, std::string("cannot write attribute ") + name);
}

bool hasAttr(hid_t obj, const char* name) { return H5Aexists(obj, name) > 0; }

std::string readStringAttr(hid_t obj, const char* name, const std::string& path) {
  if (!hasAttr(obj, name)) fail(path, std::string("no '") + name + "' attribute: not a clogsim checkpoint");
  Hid attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  Hid ftype(attr.ok() ? H5Aget_type(attr) : -1, H5Tclose);
  if (!ftype.ok() || H5Tget_class(ftype) != H5T_STRING || H5Tis_variable_str(ftype) > 0)
    fail(path, std::string("attribute '") + name + "' is not a fixed-length string");
  const std::size_t n = H5Tget_size(ftype);
  Hid mtype(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mtype, n);
  H5Tset_strpad(mtype, H5T_STR_NULLPAD);
  std::string buf(n, '\0');
  if (H5Aread(attr, mtype, buf.data()) < 0) fail(path, std::string("cannot read attribute ") + name);
  buf.resize(std::strlen(buf.c_str()));
  return buf;
}

template <class T>
T readScalarAttr(hid_t obj, const char* name, hid_t memType, const std::string& path) {
  if (!hasAttr(obj, name)) fail(path, std::string("no '") + name + "' attribute: not a clogsim checkpoint");
  Hid attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  T v{};
  if (!attr.ok() || H5Aread(attr, memType, &v) < 0) fail(path, std::string("cannot read attribute ") + name);
  return v;
}

// HDF5 file and memory types of the array element types a checkpoint holds.
template <class T>
struct H5Types;
template <>
struct H5Types<double> {
  static hid_t file() { return H5T_IEEE_F64LE; }
  static hid_t mem() { return H5T_NATIVE_DOUBLE; }
};
template <>
struct H5Types<std::uint8_t> {
  static hid_t file() { return H5T_STD_U8LE; }
  static hid_t mem() { return H5T_NATIVE_UINT8; }
};
template <>
struct H5Types<std::uint32_t> {
  static hid_t file() { return H5T_STD_U32LE; }
  static hid_t mem() { return H5T_NATIVE_UINT32; }
};
template <>
struct H5Types<std::int64_t> {
  static hid_t file() { return H5T_STD_I64LE; }
  static hid_t mem() { return H5T_NATIVE_INT64; }
};

// Creation properties without the objects' modification times, which HDF5
// records by default: the same state then gives the same checkpoint bytes
// (whenever, and on however many MPI ranks, it is written).
hid_t untimed(hid_t kind) {
  const hid_t plist = H5Pcreate(kind);
  if (plist >= 0) H5Pset_obj_track_times(plist, false);
  return plist;
}

hid_t makeGroup(hid_t file, const char* name) {
  const Hid gcpl(untimed(H5P_GROUP_CREATE), H5Pclose);
  return H5Gcreate2(file, name, H5P_DEFAULT, gcpl, H5P_DEFAULT);
}

template <class T>
void writeArray(hid_t group, const std::string& name, const std::vector<T>& v, const std::string& path) {
  const hsize_t n = v.size();
  Hid space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  const Hid dcpl(untimed(H5P_DATASET_CREATE), H5Pclose);
  Hid ds(H5Dcreate2(group, name.c_str(), H5Types<T>::file(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
  if (!ds.ok() || (n > 0 && H5Dwrite(ds, H5Types<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0))
    fail(path, "cannot write dataset " + name);
}

template <class T = double>
std::vector<T> readArray(hid_t group, const std::string& name, const std::string& path) {
  if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0) fail(path, "no dataset '" + name + "'");
  Hid ds(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
  Hid space(ds.ok() ? H5Dget_space(ds) : -1, H5Sclose);
  if (!space.ok() || H5Sget_simple_extent_ndims(space) != 1)
    fail(path, "dataset '" + name + "' is not a 1-D array");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<T> v(n);
  if (n > 0 && H5Dread(ds, H5Types<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(path, "cannot read dataset '" + name + "' (truncated or damaged file?)");
  return v;
}

void writeColloids(hid_t file, const Colloids& c, const std::string& path) {
  Hid g(makeGroup(file, "colloids"), H5Gclose);
  if (!g.ok()) fail(path, "cannot create group /colloids");
  writeArray(g, "x", c.x, path);
  writeArray(g, "y", c.y, path);
  writeArray(g, "vx", c.vx, path);
  writeArray(g, "vy", c.vy, path);
  writeArray(g, "fx", c.fx, path);
  writeArray(g, "fy", c.fy, path);
  writeArray(g, "mass", c.mass, path);
  writeArray(g, "radius", c.radius, path);
  std::vector<std::uint8_t> state(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) state[i] = static_cast<std::uint8_t>(c.state[i]);
  writeArray(g, "state", state, path);
  writeArray(g, "id", c.id, path);
  writeArray(g, "attach_step", c.attachStep, path);
}

Colloids readColloids(hid_t file, const std::string& path) {
  if (H5Lexists(file, "colloids", H5P_DEFAULT) <= 0) fail(path, "no group /colloids");
  Hid g(H5Gopen2(file, "colloids", H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail(path, "cannot open group /colloids");
  Colloids c;
  c.x = readArray(g, "x", path);
  c.y = readArray(g, "y", path);
  c.vx = readArray(g, "vx", path);
  c.vy = readArray(g, "vy", path);
  c.fx = readArray(g, "fx", path);
  c.fy = readArray(g, "fy", path);
  c.mass = readArray(g, "mass", path);
  c.radius = readArray(g, "radius", path);
  const std::vector<std::uint8_t> state = readArray<std::uint8_t>(g, "state", path);
  c.id = readArray<std::uint32_t>(g, "id", path);
  c.attachStep = readArray<std::int64_t>(g, "attach_step", path);
  const std::size_t n = c.x.size();
  for (std::size_t len : {c.y.size(), c.vx.size(), c.vy.size(), c.fx.size(), c.fy.size(), c.mass.size(),
                          c.radius.size(), state.size(), c.id.size(), c.attachStep.size()})
    if (len != n) fail(path, "the colloid arrays differ in length");
  c.state.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (state[i] > static_cast<std::uint8_t>(ColloidState::Wall))
      fail(path, "colloid state " + std::to_string(state[i]) + " is neither 0 (free) nor 1 (on a wall)");
    c.state[i] = static_cast<ColloidState>(state[i]);
  }
  return c;
}

}  // namespace

namespace {

// Everything of a checkpoint but its header, from the open HDF5 file.
// The spheres' z, vz and fz (3-D slot), when the checkpoint has them.
void readSphereDepth(hid_t file, CheckpointData& d, const std::string& path) {
  Hid g(H5Gopen2(file, "colloids", H5P_DEFAULT), H5Gclose);
  if (H5Lexists(g, "z", H5P_DEFAULT) <= 0) return;
  d.colloidZ = readArray(g, "z", path);
  d.colloidVz = readArray(g, "vz", path);
  d.colloidFz = readArray(g, "fz", path);
  const std::size_t n = d.colloids.size();
  if (d.colloidZ.size() != n || d.colloidVz.size() != n || d.colloidFz.size() != n)
    fail(path, "the colloid arrays differ in length");
}

CheckpointData readContent(hid_t file, const std::string& path) {
  if (!hasAttr(file, "format") || readStringAttr(file, "format", path) != kFormatName)
    fail(path, "an HDF5 file, but not a clogsim checkpoint");
  CheckpointData d;
  d.formatVersion = readScalarAttr<int>(file, "format_version", H5T_NATIVE_INT, path);
  if (d.formatVersion != Checkpoint::kFormatVersion && d.formatVersion != 2)
    fail(path, "checkpoint format version " + std::to_string(d.formatVersion) + ", this clogsim reads 2 and " +
                   std::to_string(Checkpoint::kFormatVersion) +
                   (d.formatVersion < 2 ? " (written by an older clogsim: continue it with that one)"
                                        : " (written by a newer clogsim)"));
  d.step = readScalarAttr<std::uint64_t>(file, "step", H5T_NATIVE_UINT64, path);
  d.program = readStringAttr(file, "program", path);
  d.configToml = readStringAttr(file, "config", path);
  if (H5Lexists(file, "solvent", H5P_DEFAULT) <= 0) fail(path, "no group /solvent");
  {
    Hid g(H5Gopen2(file, "solvent", H5P_DEFAULT), H5Gclose);
    d.solvent.x = readArray(g, "x", path);
    d.solvent.y = readArray(g, "y", path);
    d.solvent.vx = readArray(g, "vx", path);
    d.solvent.vy = readArray(g, "vy", path);
    const std::size_t n = d.solvent.x.size();
    if (d.solvent.y.size() != n || d.solvent.vx.size() != n || d.solvent.vy.size() != n)
      fail(path, "the solvent arrays differ in length");
    if (H5Lexists(g, "z", H5P_DEFAULT) > 0) {  // a 3-D slot
      d.z = readArray(g, "z", path);
      d.vz = readArray(g, "vz", path);
      if (d.z.size() != n || d.vz.size() != n) fail(path, "the solvent arrays differ in length");
    }
    d.solvent.cell.assign(n, 0);
  }
  d.colloids = readColloids(file, path);
  readSphereDepth(file, d, path);
  if (H5Lexists(file, "accumulators", H5P_DEFAULT) > 0) {
    Hid g(H5Gopen2(file, "accumulators", H5P_DEFAULT), H5Gclose);
    H5G_info_t info{};
    if (!g.ok() || H5Gget_info(g, &info) < 0) fail(path, "cannot read group /accumulators");
    for (hsize_t i = 0; i < info.nlinks; ++i) {
      const ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
      if (len < 0) fail(path, "cannot list /accumulators");
      std::string name(static_cast<std::size_t>(len) + 1, '\0');
      H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
      name.resize(static_cast<std::size_t>(len));
      d.accumulators[name] = readArray(g, name, path);
    }
  }
  return d;
}

constexpr char kHdf5Signature[] = "\x89HDF\r\n\x1a\n";

// The HDF5 file, built in memory (HDF5's core driver, no backing store): the
// library never writes to the disk, so a full disk is one failed write of
// ours, and nothing of HDF5 is left open to fail again at exit.
// The solvent arrays a checkpoint stores: x, y, vx, vy, and z, vz in 3-D.
struct SolventArrays {
  const std::vector<double> *x, *y, *vx, *vy;
  const std::vector<double>* z = nullptr;
  const std::vector<double>* vz = nullptr;
  const Spheres* spheres = nullptr;  ///< 3-D slot: the spheres' z, vz, fz go to /colloids too
  hsize_t reserve = 0;  ///< > 0: an MPI run's checkpoint of this many particles, which the ranks write
};

// An array of n elements whose storage is reserved and left unwritten: the
// ranks of an MPI run write their parts into it (no fill, no modification time).
template <class T>
void reserveArray(hid_t group, const std::string& name, hsize_t n, const std::string& path) {
  Hid space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  const Hid dcpl(untimed(H5P_DATASET_CREATE), H5Pclose);
  if (!dcpl.ok() || H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_EARLY) < 0 || H5Pset_fill_time(dcpl, H5D_FILL_TIME_NEVER) < 0)
    fail(path, "cannot set up dataset " + name);
  Hid ds(H5Dcreate2(group, name.c_str(), H5Types<T>::file(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) fail(path, "cannot create dataset " + name);
}

// Everything a checkpoint holds, into `file`. With solvent.reserve > 0 the
// solvent arrays are created for that many particles and left for the ranks
// to fill.
void writeContent(hid_t file, const State& s, const SolventArrays& solvent, const NamedArrays& accumulators,
                  const std::string& path) {
  writeStringAttr(file, "format", kFormatName, path);
  writeScalarAttr<int>(file, "format_version", H5T_NATIVE_INT, Checkpoint::kFormatVersion, path);
  writeScalarAttr<std::uint64_t>(file, "step", H5T_NATIVE_UINT64, s.step, path);
  writeScalarAttr<double>(file, "time", H5T_NATIVE_DOUBLE, s.time(), path);
  writeStringAttr(file, "program", versionString(), path);
  writeStringAttr(file, "config", toToml(s.config), path);
  {
    Hid g(makeGroup(file, "solvent"), H5Gclose);
    if (!g.ok()) fail(path, "cannot create group /solvent");
    if (solvent.reserve > 0) {
      for (const char* name : {"x", "y", "vx", "vy"}) reserveArray<double>(g, name, solvent.reserve, path);
      if (s.config.box.threeD())  // the 3-D slot's depth, after the plane's arrays as writeSlot writes them
        for (const char* name : {"z", "vz"}) reserveArray<double>(g, name, solvent.reserve, path);
    } else {
      writeArray(g, "x", *solvent.x, path);
      writeArray(g, "y", *solvent.y, path);
      writeArray(g, "vx", *solvent.vx, path);
      writeArray(g, "vy", *solvent.vy, path);
    }
    if (solvent.z) {
      writeArray(g, "z", *solvent.z, path);
      writeArray(g, "vz", *solvent.vz, path);
    }
  }
  writeColloids(file, s.colloids, path);
  if (solvent.spheres) {
    Hid g(H5Gopen2(file, "colloids", H5P_DEFAULT), H5Gclose);
    writeArray(g, "z", solvent.spheres->z, path);
    writeArray(g, "vz", solvent.spheres->vz, path);
    writeArray(g, "fz", solvent.spheres->fz, path);
  }
  {
    Hid g(makeGroup(file, "accumulators"), H5Gclose);
    if (!g.ok()) fail(path, "cannot create group /accumulators");
    for (const auto& [name, v] : accumulators) writeArray(g, name, v, path);
  }
}

std::string hdf5Image(const State& s, const SolventArrays& solvent, const NamedArrays& accumulators,
                      const std::string& path) {
  Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!fapl.ok() || H5Pset_fapl_core(fapl, 1 << 20, /*backing_store=*/0) < 0) fail(path, "cannot set up HDF5");
  Hid file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
  if (!file.ok()) fail(path, "cannot create the HDF5 image in memory");
  writeContent(file, s, solvent, accumulators, path);
  if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) fail(path, "cannot flush the HDF5 image");
  const ssize_t n = H5Fget_file_image(file, nullptr, 0);
  std::string image(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n <= 0 || H5Fget_file_image(file, image.data(), image.size()) != n) fail(path, "cannot copy the HDF5 image");
  return image;
}

// The XXH3 checksum and the length of every byte of `path` after the header,
// read in blocks of 8 MB (never whole); ok false when it cannot be read.
struct TailDigest {
  std::uint64_t digest = 0, length = 0;
  bool ok = false;
};
TailDigest digestAfterHeader(const std::string& path) {
  TailDigest t;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return t;
  if (std::fseek(f, static_cast<long>(Checkpoint::kHeaderBytes), SEEK_SET) == 0) {
    XXH3_state_t* state = XXH3_createState();
    XXH3_64bits_reset(state);
    std::vector<char> block(std::size_t{8} << 20);
    for (std::size_t got; (got = std::fread(block.data(), 1, block.size(), f)) > 0; t.length += got)
      XXH3_64bits_update(state, block.data(), got);
    t.ok = std::ferror(f) == 0;
    t.digest = XXH3_64bits_digest(state);
    XXH3_freeState(state);
  }
  std::fclose(f);
  return t;
}

// Checks a checkpoint on disk before HDF5 opens it: its header, its length
// and the checksum of every byte after the header. Throws IoError; `legacy`
// is set for a version-2 file (no header, nothing to check).
void verifyOnDisk(const std::string& path, bool& legacy) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot read: " + ec.message());
  std::string head(static_cast<std::size_t>(std::min<std::uintmax_t>(size, Checkpoint::kHeaderBytes)), '\0');
  {
    std::ifstream in(path, std::ios::binary);
    if (!in || !in.read(head.data(), static_cast<std::streamsize>(head.size())))
      fail(path, std::string("cannot read: ") + std::strerror(errno));
  }
  legacy = head.compare(0, 8, kHdf5Signature, 8) == 0;
  if (legacy) return;
  if (size == 0) fail(path, "empty file");
  const std::string magic = std::string(kFormatName) + "\n";
  if (head.size() < Checkpoint::kHeaderBytes || head.compare(0, magic.size(), magic) != 0)
    fail(path, head.compare(0, magic.size(), magic) == 0 ? "truncated: shorter than its header"
                                                          : "not a clogsim checkpoint (nor an HDF5 file)");
  unsigned long long digest = 0, length = 0;
  if (std::sscanf(head.c_str() + magic.size(), "format_version %*d\nxxh3_64 %16llx\nhdf5_bytes %llu", &digest,
                  &length) != 2)
    fail(path, "damaged: its header cannot be read");
  const std::uintmax_t have = size - Checkpoint::kHeaderBytes;
  if (have != length)
    fail(path, (have < length ? "truncated: " : "damaged: ") + std::to_string(have) + " bytes of HDF5 data, its header says " +
                   std::to_string(length));
  const TailDigest t = digestAfterHeader(path);
  if (!t.ok || t.length != have) fail(path, "cannot read");
  if (t.digest != digest) fail(path, "damaged: its checksum does not match its content (a changed or corrupted byte)");
}

}  // namespace

namespace {
std::string headerOf(std::uint64_t digest, std::uint64_t length) {
  char h[Checkpoint::kHeaderBytes] = {};
  std::snprintf(h, sizeof h, "%s\nformat_version %d\nxxh3_64 %016llx\nhdf5_bytes %llu\n", kFormatName,
                Checkpoint::kFormatVersion, static_cast<unsigned long long>(digest),
                static_cast<unsigned long long>(length));
  return std::string(h, Checkpoint::kHeaderBytes);
}
}  // namespace

std::string Checkpoint::header(std::string_view hdf5Image) {
  return headerOf(XXH3_64bits(hdf5Image.data(), hdf5Image.size()), hdf5Image.size());
}

void Checkpoint::write(const std::string& path, const State& s, const NamedArrays& accumulators) {
  silenceHdf5();
  const std::string image =
      hdf5Image(s, {&s.solvent.x, &s.solvent.y, &s.solvent.vx, &s.solvent.vy}, accumulators, path);
  writeFileAtomic(path, header(image) + image, /*sync=*/true);
}

Colloids planeColloids(const Spheres& s) {
  Colloids c;
  c.x = s.x, c.y = s.y, c.vx = s.vx, c.vy = s.vy, c.fx = s.fx, c.fy = s.fy;
  c.mass = s.mass, c.radius = s.radius, c.state = s.state, c.id = s.id, c.attachStep = s.attachStep;
  return c;
}

Spheres spheresOf(const Colloids& c, const std::vector<double>& z, const std::vector<double>& vz,
                  const std::vector<double>& fz) {
  Spheres s;
  s.x = c.x, s.y = c.y, s.vx = c.vx, s.vy = c.vy, s.fx = c.fx, s.fy = c.fy;
  s.mass = c.mass, s.radius = c.radius, s.state = c.state, s.id = c.id, s.attachStep = c.attachStep;
  s.z = z, s.vz = vz, s.fz = fz;
  return s;
}

void Checkpoint::writeSlot(const std::string& path, const Config& config, std::uint64_t step,
                           const SolventParticles3& p, const Spheres& spheres, const NamedArrays& accumulators) {
  silenceHdf5();
  State s;  // the config, the step and the spheres' 2-D part; the particles are written from p without a copy
  s.config = config;
  s.step = step;
  s.colloids = planeColloids(spheres);
  const std::string image =
      hdf5Image(s, {&p.x, &p.y, &p.vx, &p.vy, &p.z, &p.vz, spheres.size() ? &spheres : nullptr}, accumulators, path);
  writeFileAtomic(path, header(image) + image, /*sync=*/true);
}

#if defined(CLOGSIM_HAVE_MPI) && defined(H5_HAVE_PARALLEL)
namespace {
// The header of a checkpoint the ranks wrote in place: the checksum of every
// byte after the header, read back in blocks (rank 0 only).
std::string headerAfterTheFact(const std::string& path) {
  const TailDigest t = digestAfterHeader(path);
  if (!t.ok) fail(path, std::string("cannot read back: ") + std::strerror(errno));
  return headerOf(t.digest, t.length);
}

// Writes `data` (n elements from `offset` of the whole array) into dataset
// /solvent/<name>, together with the other ranks (collective MPI-IO).
// Returns "" or what went wrong: it does not throw, because unwinding would
// close the file on this rank alone (a collective call the others would not
// meet); the ranks first agree on the outcome.
std::string writeShare(hid_t group, const char* name, const double* data, hsize_t n, hsize_t offset,
                       const std::string& path) {
  Hid ds(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  Hid fileSpace(ds.ok() ? H5Dget_space(ds) : -1, H5Sclose);
  Hid memSpace(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Hid dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  if (!fileSpace.ok() || !memSpace.ok() || !dxpl.ok() || H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE) < 0)
    return problem(path, std::string("cannot open dataset /solvent/") + name);
  const herr_t selected = n > 0 ? H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, &offset, nullptr, &n, nullptr)
                                : std::min(H5Sselect_none(fileSpace), H5Sselect_none(memSpace));
  if (selected >= 0 && H5Dwrite(ds, H5T_NATIVE_DOUBLE, memSpace, fileSpace, dxpl, data) >= 0) return "";
  // MPI-IO does not hand errno back: a folder with less room than this part
  // is taken for a full disk.
  std::error_code ec;
  const fs::space_info space = fs::space(fs::path(path).parent_path(), ec);
  if (!ec && space.available < n * sizeof(double) + (std::uint64_t{1} << 20)) return writeError(path, ENOSPC);
  return problem(path, std::string("cannot write this rank's part of /solvent/") + name);
}

// Whether every rank succeeded; a rank that did not keeps its message.
bool allSucceeded(const std::string& error) {
  int ok = error.empty() ? 1 : 0, all = 0;
  MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

}  // namespace

void Checkpoint::writeCollective(const std::string& path, const State& s, const SolventIdBlock& block,
                                 const NamedArrays& accumulators, const Spheres* spheres) {
  silenceHdf5();
  const std::string tmp = path + ".tmp.mpi";
  // 1. Rank 0 alone: the file with everything but the solvent's values, its
  //    solvent arrays reserved (and a user block for our header).
  if (mpi::rank() == 0) {
    Hid fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    if (!fcpl.ok() || H5Pset_userblock(fcpl, kHeaderBytes) < 0) fail(tmp, "cannot set up HDF5");
    Hid file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) fail(tmp, std::string("cannot create: ") + std::strerror(errno));
    SolventArrays reserved{nullptr, nullptr, nullptr, nullptr};
    reserved.reserve = block.total;
    if (spheres && spheres->size() > 0) reserved.spheres = spheres;  // the 3-D slot's: z, vz, fz beside the plane
    writeContent(file, s, reserved, accumulators, tmp);
    if (H5Fclose(file.release()) < 0) fail(tmp, "cannot write (is the disk full?)");
  }
  MPI_Barrier(MPI_COMM_WORLD);
  // 2. Every rank: its block of ids, contiguous in the file. After each
  //    collective call the ranks agree on its outcome, so that they all stop
  //    (and close the file) together or go on together.
  {
    Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!fapl.ok() || H5Pset_fapl_mpio(fapl, MPI_COMM_WORLD, MPI_INFO_NULL) < 0) fail(tmp, "cannot set up MPI-IO");
    Hid file(H5Fopen(tmp.c_str(), H5F_ACC_RDWR, fapl), H5Fclose);
    Hid g(file.ok() ? H5Gopen2(file, "solvent", H5P_DEFAULT) : -1, H5Gclose);
    std::string error = g.ok() ? "" : problem(tmp, "cannot open for the ranks' writes");
    const std::vector<double>* parts[6] = {&block.x, &block.y, &block.vx, &block.vy, &block.z, &block.vz};
    const char* names[6] = {"x", "y", "vx", "vy", "z", "vz"};
    const int arrays = s.config.box.threeD() ? 6 : 4;
    bool ok = allSucceeded(error);
    for (int k = 0; k < arrays && ok; ++k) {
      error = writeShare(g, names[k], parts[k]->data(), block.count, block.first, tmp);
      ok = allSucceeded(error);
    }
    g.reset();
    const herr_t closed = file.ok() ? H5Fclose(file.release()) : 0;
    if (ok && closed < 0) error = problem(tmp, "cannot write (is the disk full?)");
    mpi::failTogether(error, problem(tmp, "another rank could not write its part"));
  }
  // 3. Rank 0: the checksum into the header, then the rename.
  if (mpi::rank() != 0) return;
  const std::string head = headerAfterTheFact(tmp);
  std::FILE* f = std::fopen(tmp.c_str(), "r+b");
  const bool ok = f && std::fwrite(head.data(), 1, head.size(), f) == head.size() && std::fflush(f) == 0 &&
                  ::fsync(::fileno(f)) == 0;
  const int err = errno;
  if (f) std::fclose(f);
  if (!ok) throw IoError(writeError(tmp, err));
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw IoError(writeError(path, errno));
  fsyncDirectory(path);
}
#endif

CheckpointData Checkpoint::read(const std::string& path) {
  silenceHdf5();
  if (!fs::is_regular_file(path)) fail(path, "no such file");
  bool legacy = false;
  verifyOnDisk(path, legacy);
  // HDF5 finds its superblock after our header (a user block) by itself.
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) fail(path, legacy ? "cannot open as HDF5 (truncated or damaged file?)" : "not an HDF5 file");
  CheckpointData d = readContent(file, path);
  if (legacy != (d.formatVersion == 2)) fail(path, "damaged: header and format version disagree");
  d.verified = !legacy;
  return d;
}

std::string Checkpoint::folder(const std::string& runDir) {
  return (fs::path(runDir) / "checkpoints").string();
}

std::string Checkpoint::pathFor(const std::string& runDir, std::uint64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%012llu.h5", static_cast<unsigned long long>(step));
  return (fs::path(folder(runDir)) / name).string();
}

namespace {
// Completed checkpoints of a folder, oldest first (the zero-padded step sorts by name).
std::vector<fs::path> listCheckpoints(const std::string& dir) {
  std::vector<fs::path> v;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".h5") v.push_back(e.path());
  }
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

std::vector<std::string> Checkpoint::all(const std::string& runDir) {
  std::vector<std::string> v;
  for (const fs::path& p : listCheckpoints(folder(runDir))) v.push_back(p.string());
  return v;
}

std::string Checkpoint::find(const std::string& arg) {
  if (fs::is_regular_file(arg)) return arg;
  if (!fs::is_directory(arg))
    throw IoError("restart: '" + arg + "' is neither a run folder nor a checkpoint file");
  const std::vector<fs::path> all = listCheckpoints(folder(arg));
  if (all.empty())
    throw IoError("restart: run folder '" + arg + "' holds no checkpoint (" + folder(arg) +
                  "/checkpoint_*.h5)");
  return all.back().string();
}

HdfCheckpointer::HdfCheckpointer(std::string runDir) : runDir_(std::move(runDir)) {
  std::error_code ec;
  fs::create_directories(Checkpoint::folder(runDir_), ec);
  if (ec) throw IoError("cannot create '" + Checkpoint::folder(runDir_) + "': " + ec.message());
}

std::string HdfCheckpointer::write(const State& s, const NamedArrays& accumulators) {
  const std::string path = Checkpoint::pathFor(runDir_, s.step);
  Checkpoint::write(path, s, accumulators);
  Checkpoint::prune(runDir_);
  return path;
}

CollectiveCheckpointer::CollectiveCheckpointer(std::string runDir, const DistributedSolvent& share)
    : runDir_(std::move(runDir)), share_(share) {
  if (mpi::rank() != 0) return;
  std::error_code ec;
  fs::create_directories(Checkpoint::folder(runDir_), ec);
  if (ec) throw IoError("cannot create '" + Checkpoint::folder(runDir_) + "': " + ec.message());
}

std::string CollectiveCheckpointer::write(const State& s, const NamedArrays& accumulators) {
  State meta;
  meta.config = s.config;
  meta.step = s.step;
  meta.colloids = share_.colloids();
  return Checkpoint::writeCollectiveIn(runDir_, meta, share_.idBlock(), accumulators);
}

std::string Checkpoint::writeCollectiveIn(const std::string& runDir, const State& meta, const SolventIdBlock& block,
                                          const NamedArrays& accumulators, const Spheres* spheres) {
  const std::string path = pathFor(runDir, meta.step);
#if defined(CLOGSIM_HAVE_MPI) && defined(H5_HAVE_PARALLEL)
  if (spheres && spheres->size() > 0) {
    State withSpheres = meta;
    withSpheres.colloids = planeColloids(*spheres);
    writeCollective(path, withSpheres, block, accumulators, spheres);
  } else {
    writeCollective(path, meta, block, accumulators);
  }
  if (mpi::rank() == 0) prune(runDir);
#else
  (void)block, (void)accumulators, (void)spheres;
  fail(path, "this clogsim was built without MPI and parallel HDF5");
#endif
  return path;
}

void Checkpoint::prune(const std::string& runDir) {
  const std::vector<fs::path> all = listCheckpoints(folder(runDir));
  for (std::size_t i = 0; i + kKeep < all.size(); ++i) fs::remove(all[i]);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder(runDir), ec))
    if (e.path().filename().string().find(".h5.tmp.") != std::string::npos) fs::remove(e.path(), ec);
}

}  // namespace clogsim
