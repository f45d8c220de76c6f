// A thin layer over HDF5's C API for the files the project writes (results.h5): groups, string
// attributes, fixed arrays, and tables that grow along their first axis as a run goes. Every
// dataset is chunked and compressed (shuffle + deflate) and carries a `unit` attribute. HDF5's own
// error printing is off: every failure throws WriteError (sim/core/output_file.hpp) naming the
// file, the object and the innermost reason of HDF5's error stack (a full disk says so).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pushbelt {

enum class H5Type { f64, f32, i32 };

class H5File;

// A dataset of shape (rows, row_shape...) that grows by whole rows. A row is row_size() values in
// C order; append() takes whole rows of the dataset's type (double for f64 and f32, int for i32).
class H5Table {
 public:
  H5Table() = default;
  ~H5Table();
  H5Table(H5Table&& o) noexcept;
  H5Table& operator=(H5Table&& o) noexcept;
  H5Table(const H5Table&) = delete;
  H5Table& operator=(const H5Table&) = delete;

  void append(const double* values, long long rows);
  void append(const int* values, long long rows);
  void append(const std::vector<double>& values) { append(values.data(), (long long)(values.size() / row_size())); }
  void append(const std::vector<int>& values) { append(values.data(), (long long)(values.size() / row_size())); }
  // Cuts the table to its first `rows` rows (a resumed run drops what came after its checkpoint).
  void truncate(long long rows);
  long long rows() const { return rows_; }
  long long row_size() const { return row_size_; }
  bool is_open() const { return id_ >= 0; }
  const std::string& name() const { return name_; }

 private:
  friend class H5File;
  void grow(long long rows, const void* values, std::int64_t mem_type);
  std::int64_t id_ = -1;
  std::int64_t file_type_ = -1;
  std::vector<unsigned long long> shape_;  // current, rows first
  long long rows_ = 0, row_size_ = 1;
  std::string file_, name_;
};

class H5File {
 public:
  H5File() = default;
  ~H5File();
  H5File(H5File&& o) noexcept;
  H5File& operator=(H5File&& o) noexcept;
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  // Creates (replacing) `path`. A symlink at `path` is removed, not written through.
  static H5File create(const std::string& path);
  // Opens an existing file to go on writing it (a resumed run); read-only when `writable` is false.
  static H5File open(const std::string& path, bool writable = true);
  bool is_open() const { return id_ >= 0; }
  const std::string& path() const { return path_; }

  // Creates the group and the groups above it ("/wear/sheave").
  void create_group(const std::string& group);
  // A string attribute on a group or dataset ("/" is the root).
  void set_attribute(const std::string& object, const std::string& name, const std::string& value);
  void set_attribute(const std::string& object, const std::string& name, double value);
  // A dataset of fixed shape, written whole, with its unit.
  void write_array(const std::string& name, const std::vector<double>& values, const std::vector<long long>& shape,
                   const std::string& unit, H5Type type = H5Type::f64);
  void write_array(const std::string& name, const std::vector<int>& values, const std::vector<long long>& shape,
                   const std::string& unit);
  // A growing table of rows of `row_shape` (empty: scalars), chunked by `chunk_rows` rows.
  H5Table create_table(const std::string& name, const std::vector<long long>& row_shape, H5Type type, const std::string& unit,
                       long long chunk_rows);
  H5Table open_table(const std::string& name);
  bool exists(const std::string& name) const;
  // Reading back (results.xmf describes the datasets it finds): a dataset's shape, and its values.
  std::vector<long long> shape(const std::string& name) const;
  std::vector<int> read_ints(const std::string& name) const;
  std::vector<double> read_doubles(const std::string& name) const;
  // Everything written so far on the disk (before a checkpoint that counts the rows).
  void flush();
  // Flushes and closes; throws WriteError when the data did not reach the disk.
  void close();

 private:
  std::int64_t id_ = -1;
  std::string path_;
};

// The innermost message of HDF5's error stack of the calling thread (empty when there is none).
std::string hdf5_error_reason();

}  // namespace pushbelt
