#include "hdf5_time_series.h"

#include <algorithm>
#include <cerrno>
#include <stdexcept>

#include "hdf5_attributes.h"

namespace slung {

namespace {
constexpr std::int64_t kChunkValues = 4096;  // 32 KiB of float64 per chunk.
}

Hdf5TimeSeries::Hdf5TimeSeries(hid_t file, std::string path, SignalInfo info, std::string time_path)
    : path_(std::move(path)), info_(std::move(info)) {
  for (int d : info_.shape) {
    if (d <= 0) {
      throw std::invalid_argument("Hdf5TimeSeries '" + path_ + "': shape entry " +
                                  std::to_string(d) + " must be positive");
    }
  }
  row_size_ = info_.size();
  chunk_rows_ = static_cast<int>(std::max<std::int64_t>(1, kChunkValues / row_size_));

  std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{static_cast<hsize_t>(chunk_rows_)};
  for (int d : info_.shape) {
    dims.push_back(static_cast<hsize_t>(d));
    max_dims.push_back(static_cast<hsize_t>(d));
    chunk.push_back(static_cast<hsize_t>(d));
  }
  const int rank = static_cast<int>(dims.size());
  Hdf5Handle space(H5Screate_simple(rank, dims.data(), max_dims.data()), H5Sclose,
                   "H5Screate_simple(" + path_ + ")");
  Hdf5Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "H5Pcreate(dataset create)");
  CheckHdf5(H5Pset_chunk(dcpl.get(), rank, chunk.data()), "H5Pset_chunk(" + path_ + ")");
  CheckHdf5(H5Pset_shuffle(dcpl.get()), "H5Pset_shuffle(" + path_ + ")");
  CheckHdf5(H5Pset_deflate(dcpl.get(), 4), "H5Pset_deflate(" + path_ + ")");
  Hdf5Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "H5Pcreate(link create)");
  CheckHdf5(H5Pset_create_intermediate_group(lcpl.get(), 1), "H5Pset_create_intermediate_group");
  // The default chunk cache keeps rewritten chunks in memory until the file's
  // flush, which writes them together with the chunk index. Without it every
  // partial-chunk write reallocates the chunk on disk, and a kill between
  // flushes can leave the on-disk index pointing at space already reused.
  dataset_ = Hdf5Handle(H5Dcreate2(file, path_.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(),
                                   dcpl.get(), H5P_DEFAULT),
                        H5Dclose, "H5Dcreate2(" + path_ + ")");
  WriteStringAttribute(dataset_.get(), "units", info_.units);
  WriteStringAttribute(dataset_.get(), "frame", info_.frame);
  WriteStringAttribute(dataset_.get(), "description", info_.description);
  WriteStringAttribute(dataset_.get(), "time", time_path);
  buffer_.reserve(static_cast<size_t>(chunk_rows_ * row_size_));
}

void Hdf5TimeSeries::Append(const double* row) {
  if (!dataset_) {
    throw std::logic_error("Hdf5TimeSeries '" + path_ + "': Append after the file was closed");
  }
  buffer_.insert(buffer_.end(), row, row + row_size_);
  if (buffered_rows() < chunk_rows_) return;
  errno = 0;
  try {
    Flush();
  } catch (const Hdf5Error& e) {
    if (on_write_error_) on_write_error_(e.what(), errno);
    throw;
  }
}

void Hdf5TimeSeries::Flush() {
  if (!dataset_ || buffer_.empty()) return;
  if (guard_) guard_(buffered_bytes());
  const std::int64_t n = buffered_rows();
  std::vector<hsize_t> new_dims{static_cast<hsize_t>(written_rows_ + n)};
  std::vector<hsize_t> start{static_cast<hsize_t>(written_rows_)};
  std::vector<hsize_t> count{static_cast<hsize_t>(n)};
  for (int d : info_.shape) {
    new_dims.push_back(static_cast<hsize_t>(d));
    start.push_back(0);
    count.push_back(static_cast<hsize_t>(d));
  }
  const int rank = static_cast<int>(new_dims.size());
  CheckHdf5(H5Dset_extent(dataset_.get(), new_dims.data()), "H5Dset_extent(" + path_ + ")");
  Hdf5Handle file_space(H5Dget_space(dataset_.get()), H5Sclose, "H5Dget_space(" + path_ + ")");
  CheckHdf5(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr,
                                count.data(), nullptr),
            "H5Sselect_hyperslab(" + path_ + ")");
  Hdf5Handle memory_space(H5Screate_simple(rank, count.data(), nullptr), H5Sclose,
                          "H5Screate_simple(memory)");
  CheckHdf5(H5Dwrite(dataset_.get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                     H5P_DEFAULT, buffer_.data()),
            "H5Dwrite(" + path_ + ")");
  written_rows_ += n;
  buffer_.clear();
}

void Hdf5TimeSeries::Close() {
  Flush();
  dataset_.reset();
}

}  // namespace slung
