#pragma once
// A small RAII wrapper over the HDF5 C API: the datasets and attributes the
// project writes (meshes, snapshots, crack networks, campaign bulk data).
// Paths are absolute inside the file ("/mesh/vertices"); missing groups are
// created on write.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace sdgfrac::io {

class Hdf5File {
 public:
  enum class Mode { create_truncate, read_only, read_write };

  Hdf5File(const std::filesystem::path& path, Mode mode);
  ~Hdf5File();
  Hdf5File(Hdf5File&& other) noexcept;
  Hdf5File& operator=(Hdf5File&& other) noexcept;
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  /// Row-major dataset of shape `dims` (product of dims == data.size()).
  void write(const std::string& path, std::span<const double> data, const std::vector<std::size_t>& dims);
  void write(const std::string& path, std::span<const std::int32_t> data, const std::vector<std::size_t>& dims);
  void write(const std::string& path, std::span<const std::int64_t> data, const std::vector<std::size_t>& dims);

  void write_attribute(const std::string& object, const std::string& name, const std::string& value);
  void write_attribute(const std::string& object, const std::string& name, double value);

  std::vector<double> read_doubles(const std::string& path, std::vector<std::size_t>* dims = nullptr) const;
  std::vector<std::int32_t> read_int32(const std::string& path, std::vector<std::size_t>* dims = nullptr) const;
  std::vector<std::int64_t> read_int64(const std::string& path, std::vector<std::size_t>* dims = nullptr) const;
  std::string read_string_attribute(const std::string& object, const std::string& name) const;
  double read_double_attribute(const std::string& object, const std::string& name) const;

  bool exists(const std::string& path) const;
  /// Creates the group and its parents if missing.
  void ensure_group(const std::string& path);
  /// Flushes buffers to disk.
  void flush();

  const std::filesystem::path& path() const { return path_; }

 private:
  long long id_ = -1;  // hid_t
  std::filesystem::path path_;
};

}  // namespace sdgfrac::io
