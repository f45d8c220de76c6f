#include "sim/core/hdf5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <utility>

#include "sim/core/output_file.hpp"

namespace pushbelt {
namespace {

// HDF5 prints its error stack to stderr by default; the project reports errors itself, once.
// Nor does the library close files at exit: a file whose close failed (a full disk) stays in its
// tables, and HDF5 1.10's exit handler crashes on it. Every file is closed by its owner.
bool silence_hdf5() {
  H5dont_atexit();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return true;
}
const bool silenced = silence_hdf5();

herr_t innermost(unsigned, const H5E_error2_t* e, void* out) {
  if (e && e->desc) *static_cast<std::string*>(out) = e->desc;
  return 0;
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  std::string reason = hdf5_error_reason();
  throw WriteError(file, what + (reason.empty() ? "" : ": " + reason));
}

// Closes an HDF5 handle of any kind at the end of a scope.
struct Handle {
  hid_t id;
  explicit Handle(hid_t i) : id(i) {}
  ~Handle() {
    if (id >= 0) H5Idec_ref(id);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id; }
};

hid_t file_type_of(H5Type t) {
  switch (t) {
    case H5Type::f32: return H5T_IEEE_F32LE;
    case H5Type::i32: return H5T_STD_I32LE;
    case H5Type::f64: break;
  }
  return H5T_IEEE_F64LE;
}

// Chunked, shuffled and deflated: positions and forces of neighbouring bodies share their leading
// bytes, which the shuffle puts side by side for the compressor.
hid_t compressed_layout(const std::vector<hsize_t>& chunk) {
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, int(chunk.size()), chunk.data());
  H5Pset_shuffle(dcpl);
  H5Pset_deflate(dcpl, 4);
  return dcpl;
}

void write_text_attribute(const std::string& file, hid_t object, const std::string& name, const std::string& unit) {
  // Variable-length UTF-8: h5py reads it as str, MATLAB and ParaView as text.
  const Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  const Handle attr(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT));
  const char* text = unit.c_str();
  if (attr < 0 || H5Awrite(attr, type, &text) < 0) fail(file, "attribute " + name);
}

}  // namespace

std::string hdf5_error_reason() {
  std::string msg;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, innermost, &msg);
  // The file driver's message carries the system's reason ("No space left on device").
  const std::string tag = "error message = '";
  if (const auto at = msg.find(tag); at != std::string::npos) {
    const auto end = msg.find('\'', at + tag.size());
    return msg.substr(at + tag.size(), end == std::string::npos ? std::string::npos : end - at - tag.size());
  }
  return msg;
}

// ---- H5Table

H5Table::~H5Table() {
  if (id_ >= 0) H5Dclose(id_);
}
H5Table::H5Table(H5Table&& o) noexcept { *this = std::move(o); }
H5Table& H5Table::operator=(H5Table&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0) H5Dclose(id_);
    id_ = std::exchange(o.id_, -1);
    file_type_ = o.file_type_;
    shape_ = std::move(o.shape_);
    rows_ = o.rows_;
    row_size_ = o.row_size_;
    file_ = std::move(o.file_);
    name_ = std::move(o.name_);
  }
  return *this;
}

void H5Table::grow(long long rows, const void* values, std::int64_t mem_type) {
  if (rows <= 0) return;
  std::vector<hsize_t> extent(shape_.begin(), shape_.end());
  extent[0] = hsize_t(rows_ + rows);
  if (H5Dset_extent(id_, extent.data()) < 0) fail(file_, "dataset " + name_ + ": growing it");
  const Handle file_space(H5Dget_space(id_));
  std::vector<hsize_t> start(extent.size(), 0), count(extent.begin(), extent.end());
  start[0] = hsize_t(rows_);
  count[0] = hsize_t(rows);
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  const Handle mem_space(H5Screate_simple(int(count.size()), count.data(), nullptr));
  if (H5Dwrite(id_, hid_t(mem_type), mem_space, file_space, H5P_DEFAULT, values) < 0) fail(file_, "dataset " + name_);
  rows_ += rows;
  shape_[0] = hsize_t(rows_);
}

void H5Table::append(const double* values, long long rows) { grow(rows, values, H5T_NATIVE_DOUBLE); }
void H5Table::append(const int* values, long long rows) { grow(rows, values, H5T_NATIVE_INT); }

void H5Table::truncate(long long rows) {
  if (rows >= rows_) return;
  std::vector<hsize_t> extent(shape_.begin(), shape_.end());
  extent[0] = hsize_t(std::max(0LL, rows));
  if (H5Dset_extent(id_, extent.data()) < 0) fail(file_, "dataset " + name_ + ": cutting it");
  rows_ = (long long)extent[0];
  shape_[0] = extent[0];
}

// ---- H5File

H5File::~H5File() {
  if (id_ >= 0) H5Fclose(id_);
}
H5File::H5File(H5File&& o) noexcept { *this = std::move(o); }
H5File& H5File::operator=(H5File&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0) H5Fclose(id_);
    id_ = std::exchange(o.id_, -1);
    path_ = std::move(o.path_);
  }
  return *this;
}

H5File H5File::create(const std::string& path) {
  (void)silenced;
  std::error_code ec;
  if (std::filesystem::is_symlink(path, ec)) std::filesystem::remove(path, ec);
  H5File f;
  f.path_ = path;
  f.id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f.id_ < 0) fail(path, "creating the HDF5 file");
  return f;
}

H5File H5File::open(const std::string& path, bool writable) {
  (void)silenced;
  H5File f;
  f.path_ = path;
  f.id_ = H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f.id_ < 0) fail(path, "opening the HDF5 file");
  return f;
}

bool H5File::exists(const std::string& name) const {
  if (name == "/") return true;
  // Every link on the way must exist before the last is asked for.
  std::size_t at = 1;
  while (true) {
    const std::size_t next = name.find('/', at);
    const std::string part = name.substr(0, next);
    if (H5Lexists(id_, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    at = next + 1;
  }
}

void H5File::create_group(const std::string& group) {
  if (exists(group)) return;
  const Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl, 1);
  const Handle g(H5Gcreate2(id_, group.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT));
  if (g < 0) fail(path_, "group " + group);
}

void H5File::set_attribute(const std::string& object, const std::string& name, const std::string& value) {
  const Handle o(H5Oopen(id_, object.c_str(), H5P_DEFAULT));
  if (o < 0) fail(path_, "object " + object);
  write_text_attribute(path_, o, name, value);
}

void H5File::set_attribute(const std::string& object, const std::string& name, double value) {
  const Handle o(H5Oopen(id_, object.c_str(), H5P_DEFAULT));
  if (o < 0) fail(path_, "object " + object);
  const Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists(o, name.c_str()) > 0) H5Adelete(o, name.c_str());
  const Handle attr(H5Acreate2(o, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT));
  if (attr < 0 || H5Awrite(attr, H5T_NATIVE_DOUBLE, &value) < 0) fail(path_, "attribute " + name + " of " + object);
}

namespace {

// A whole dataset of fixed shape; chunked and compressed when it holds anything.
void write_fixed(const std::string& file, hid_t id, const std::string& name, const void* values, hid_t mem_type, hid_t file_type,
                 const std::vector<long long>& shape, const std::string& unit) {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  const Handle space(H5Screate_simple(int(dims.size()), dims.data(), nullptr));
  const Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl, 1);
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  std::vector<hsize_t> chunk(dims);
  // Chunks of at most about 1 MB along the first axis.
  if (!chunk.empty()) {
    const hsize_t row = total / std::max<hsize_t>(1, dims[0]);
    chunk[0] = std::clamp<hsize_t>(hsize_t(131072) / std::max<hsize_t>(1, row), 1, std::max<hsize_t>(1, dims[0]));
  }
  const Handle dcpl(total > 0 && !dims.empty() ? compressed_layout(chunk) : H5Pcreate(H5P_DATASET_CREATE));
  if (H5Lexists(id, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(id, name.c_str(), H5P_DEFAULT);
  const Handle ds(H5Dcreate2(id, name.c_str(), file_type, space, lcpl, dcpl, H5P_DEFAULT));
  if (ds < 0) fail(file, "dataset " + name);
  if (total > 0 && H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0) fail(file, "dataset " + name);
  write_text_attribute(file, ds, "unit", unit);
}

}  // namespace

void H5File::write_array(const std::string& name, const std::vector<double>& values, const std::vector<long long>& shape,
                         const std::string& unit, H5Type type) {
  write_fixed(path_, id_, name, values.data(), H5T_NATIVE_DOUBLE, file_type_of(type), shape, unit);
}

void H5File::write_array(const std::string& name, const std::vector<int>& values, const std::vector<long long>& shape,
                         const std::string& unit) {
  write_fixed(path_, id_, name, values.data(), H5T_NATIVE_INT, H5T_STD_I32LE, shape, unit);
}

H5Table H5File::create_table(const std::string& name, const std::vector<long long>& row_shape, H5Type type, const std::string& unit,
                             long long chunk_rows) {
  std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{hsize_t(std::max(1LL, chunk_rows))};
  long long row = 1;
  for (long long n : row_shape) {
    dims.push_back(hsize_t(n));
    max.push_back(hsize_t(n));
    chunk.push_back(hsize_t(std::max(1LL, n)));
    row *= n;
  }
  const Handle space(H5Screate_simple(int(dims.size()), dims.data(), max.data()));
  const Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl, 1);
  const Handle dcpl(compressed_layout(chunk));
  H5Table t;
  t.file_ = path_;
  t.name_ = name;
  t.file_type_ = file_type_of(type);
  t.id_ = H5Dcreate2(id_, name.c_str(), t.file_type_, space, lcpl, dcpl, H5P_DEFAULT);
  if (t.id_ < 0) fail(path_, "dataset " + name);
  write_text_attribute(path_, t.id_, "unit", unit);
  t.shape_.assign(dims.begin(), dims.end());
  t.row_size_ = row;
  return t;
}

H5Table H5File::open_table(const std::string& name) {
  H5Table t;
  t.file_ = path_;
  t.name_ = name;
  t.id_ = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
  if (t.id_ < 0) fail(path_, "dataset " + name);
  const Handle space(H5Dget_space(t.id_));
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(std::size_t(std::max(rank, 1)), 0);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  t.shape_.assign(dims.begin(), dims.end());
  t.rows_ = (long long)dims[0];
  t.row_size_ = 1;
  for (std::size_t i = 1; i < dims.size(); ++i) t.row_size_ *= (long long)dims[i];
  return t;
}

std::vector<long long> H5File::shape(const std::string& name) const {
  const Handle ds(H5Dopen2(id_, name.c_str(), H5P_DEFAULT));
  if (ds < 0) fail(path_, "dataset " + name);
  const Handle space(H5Dget_space(ds));
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(std::size_t(std::max(rank, 0)), 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

namespace {

template <class T>
std::vector<T> read_all(hid_t file, const std::string& path, const std::string& name, hid_t mem_type) {
  const Handle ds(H5Dopen2(file, name.c_str(), H5P_DEFAULT));
  if (ds < 0) fail(path, "dataset " + name);
  const Handle space(H5Dget_space(ds));
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<T> v(std::size_t(std::max<hssize_t>(n, 0)));
  if (n > 0 && H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) fail(path, "reading dataset " + name);
  return v;
}

}  // namespace

std::vector<int> H5File::read_ints(const std::string& name) const { return read_all<int>(id_, path_, name, H5T_NATIVE_INT); }
std::vector<double> H5File::read_doubles(const std::string& name) const { return read_all<double>(id_, path_, name, H5T_NATIVE_DOUBLE); }

void H5File::flush() {
  if (id_ >= 0 && H5Fflush(id_, H5F_SCOPE_GLOBAL) < 0) fail(path_, "flushing to the disk");
}

void H5File::close() {
  if (id_ < 0) return;
  flush();
  const hid_t id = std::exchange(id_, -1);
  if (H5Fclose(id) < 0) fail(path_, "closing");
}

}  // namespace pushbelt
