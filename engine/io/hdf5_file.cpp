#include "sdgfrac/io/hdf5_file.hpp"

#include <hdf5.h>

#include <functional>
#include <numeric>
#include <stdexcept>

namespace sdgfrac::io {

namespace {

hid_t as_hid(long long id) { return static_cast<hid_t>(id); }

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error("HDF5 " + file.string() + ": " + what);
}

/// Closes an HDF5 handle with the given close function at scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

std::size_t element_count(const std::vector<std::size_t>& dims) {
  return std::accumulate(dims.begin(), dims.end(), std::size_t{1}, std::multiplies<>());
}

void write_dataset(hid_t file, const std::filesystem::path& name, const std::string& path, hid_t type, const void* data,
                   std::size_t size, const std::vector<std::size_t>& dims) {
  if (element_count(dims) != size) fail(name, path + ": data size does not match its shape");
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0) H5Ldelete(file, path.c_str(), H5P_DEFAULT);
  std::vector<hsize_t> hdims(dims.begin(), dims.end());
  Handle space{H5Screate_simple(static_cast<int>(hdims.size()), hdims.data(), nullptr), H5Sclose};
  Handle lcpl{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(lcpl.id, 1);
  Handle set{H5Dcreate2(file, path.c_str(), type, space.id, lcpl.id, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail(name, "cannot create dataset " + path);
  if (size > 0 && H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(name, "cannot write dataset " + path);
}

template <class T>
std::vector<T> read_dataset(hid_t file, const std::filesystem::path& name, const std::string& path, hid_t type,
                            std::vector<std::size_t>* dims) {
  Handle set{H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail(name, "no dataset " + path);
  Handle space{H5Dget_space(set.id), H5Sclose};
  int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<hsize_t> hdims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space.id, hdims.data(), nullptr);
  std::vector<std::size_t> d(hdims.begin(), hdims.end());
  std::vector<T> out(element_count(d));
  if (!out.empty() && H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(name, "cannot read dataset " + path);
  if (dims) *dims = d;
  return out;
}

}  // namespace

Hdf5File::Hdf5File(const std::filesystem::path& path, Mode mode) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by exceptions
  hid_t id = -1;
  switch (mode) {
    case Mode::create_truncate: id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT); break;
    case Mode::read_only: id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT); break;
    case Mode::read_write: id = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT); break;
  }
  if (id < 0) fail(path, "cannot open");
  id_ = id;
}

Hdf5File::~Hdf5File() {
  if (id_ >= 0) H5Fclose(as_hid(id_));
}

Hdf5File::Hdf5File(Hdf5File&& other) noexcept : id_(other.id_), path_(std::move(other.path_)) { other.id_ = -1; }

Hdf5File& Hdf5File::operator=(Hdf5File&& other) noexcept {
  if (this != &other) {
    if (id_ >= 0) H5Fclose(as_hid(id_));
    id_ = other.id_;
    path_ = std::move(other.path_);
    other.id_ = -1;
  }
  return *this;
}

void Hdf5File::write(const std::string& path, std::span<const double> data, const std::vector<std::size_t>& dims) {
  write_dataset(as_hid(id_), path_, path, H5T_NATIVE_DOUBLE, data.data(), data.size(), dims);
}
void Hdf5File::write(const std::string& path, std::span<const std::int32_t> data,
                     const std::vector<std::size_t>& dims) {
  write_dataset(as_hid(id_), path_, path, H5T_NATIVE_INT32, data.data(), data.size(), dims);
}
void Hdf5File::write(const std::string& path, std::span<const std::int64_t> data,
                     const std::vector<std::size_t>& dims) {
  write_dataset(as_hid(id_), path_, path, H5T_NATIVE_INT64, data.data(), data.size(), dims);
}

std::vector<double> Hdf5File::read_doubles(const std::string& path, std::vector<std::size_t>* dims) const {
  return read_dataset<double>(as_hid(id_), path_, path, H5T_NATIVE_DOUBLE, dims);
}
std::vector<std::int32_t> Hdf5File::read_int32(const std::string& path, std::vector<std::size_t>* dims) const {
  return read_dataset<std::int32_t>(as_hid(id_), path_, path, H5T_NATIVE_INT32, dims);
}
std::vector<std::int64_t> Hdf5File::read_int64(const std::string& path, std::vector<std::size_t>* dims) const {
  return read_dataset<std::int64_t>(as_hid(id_), path_, path, H5T_NATIVE_INT64, dims);
}

void Hdf5File::write_attribute(const std::string& object, const std::string& name, const std::string& value) {
  ensure_group(object);
  if (H5Aexists_by_name(as_hid(id_), object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(as_hid(id_), object.c_str(), name.c_str(), H5P_DEFAULT);
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, std::max<std::size_t>(value.size(), 1));
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate_by_name(as_hid(id_), object.c_str(), name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT,
                                H5P_DEFAULT),
              H5Aclose};
  if (attr.id < 0) fail(path_, "cannot create attribute " + object + "@" + name);
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  H5Awrite(attr.id, type.id, padded.data());
}

void Hdf5File::write_attribute(const std::string& object, const std::string& name, double value) {
  ensure_group(object);
  if (H5Aexists_by_name(as_hid(id_), object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(as_hid(id_), object.c_str(), name.c_str(), H5P_DEFAULT);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate_by_name(as_hid(id_), object.c_str(), name.c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose};
  if (attr.id < 0) fail(path_, "cannot create attribute " + object + "@" + name);
  H5Awrite(attr.id, H5T_NATIVE_DOUBLE, &value);
}

std::string Hdf5File::read_string_attribute(const std::string& object, const std::string& name) const {
  Handle attr{H5Aopen_by_name(as_hid(id_), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0) fail(path_, "no attribute " + object + "@" + name);
  Handle type{H5Aget_type(attr.id), H5Tclose};
  std::string value(H5Tget_size(type.id), '\0');
  H5Aread(attr.id, type.id, value.data());
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return value;
}

double Hdf5File::read_double_attribute(const std::string& object, const std::string& name) const {
  Handle attr{H5Aopen_by_name(as_hid(id_), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0) fail(path_, "no attribute " + object + "@" + name);
  double value = 0;
  H5Aread(attr.id, H5T_NATIVE_DOUBLE, &value);
  return value;
}

bool Hdf5File::exists(const std::string& path) const {
  if (path == "/" || path.empty()) return true;
  // H5Lexists needs every parent to exist: walk the path.
  std::size_t pos = 1;
  while (true) {
    std::size_t next = path.find('/', pos);
    std::string prefix = path.substr(0, next);
    if (H5Lexists(as_hid(id_), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

void Hdf5File::ensure_group(const std::string& path) {
  if (exists(path)) return;
  Handle lcpl{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(lcpl.id, 1);
  Handle group{H5Gcreate2(as_hid(id_), path.c_str(), lcpl.id, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  if (group.id < 0) fail(path_, "cannot create group " + path);
}

void Hdf5File::flush() { H5Fflush(as_hid(id_), H5F_SCOPE_GLOBAL); }

}  // namespace sdgfrac::io
