#include "hdf5_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "hdf5_attributes.h"

#ifndef SLUNG_VERSION
#error "SLUNG_VERSION must be defined by the build"
#endif
#ifndef SLUNG_GIT_SHA
#error "SLUNG_GIT_SHA must be defined by the build"
#endif
#ifndef SLUNG_GIT_DIRTY
#error "SLUNG_GIT_DIRTY must be defined by the build"
#endif

namespace slung {

Hdf5File::Hdf5File(std::string path, bool overwrite)
    : path_(std::move(path)), partial_path_(path_ + ".partial") {
  if (path_.empty()) {
    throw std::invalid_argument("Hdf5File: the output path is empty; pass a file name like run.h5");
  }
  SilenceHdf5ErrorPrinting();
  if (!overwrite) {
    for (const std::string& p : {path_, partial_path_}) {
      std::error_code ec;
      if (std::filesystem::exists(p, ec)) {
        throw std::invalid_argument("Hdf5File: output '" + p +
                                    "' already exists; choose another name or allow overwriting");
      }
    }
  }
  const unsigned flags = overwrite ? H5F_ACC_TRUNC : H5F_ACC_EXCL;
  file_ = Hdf5Handle(H5Fcreate(partial_path_.c_str(), flags, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                     "cannot create HDF5 file '" + partial_path_ + "'");
  SetAttribute("slung_version", std::string(SLUNG_VERSION));
  SetAttribute("git_sha", std::string(SLUNG_GIT_SHA));
  SetAttribute("git_dirty", static_cast<std::int64_t>(SLUNG_GIT_DIRTY));
  last_flush_ = std::chrono::steady_clock::now();
}

Hdf5File::~Hdf5File() {
  if (!file_) return;
  // Keep what was logged readable in the .partial file.
  for (auto& s : series_) {
    try {
      s->Close();
    } catch (const std::exception&) {
      // Destructors must not throw; the .partial file is reported as incomplete anyway.
    }
  }
  file_.reset();
}

void Hdf5File::CheckOpen(const std::string& what) const {
  if (!file_) throw std::logic_error("Hdf5File '" + path_ + "': " + what + " after Close()");
}

void Hdf5File::SetAttribute(const std::string& name, const std::string& value) {
  CheckOpen("SetAttribute(" + name + ")");
  WriteStringAttribute(file_.get(), name, value);
}

void Hdf5File::SetAttribute(const std::string& name, std::int64_t value) {
  CheckOpen("SetAttribute(" + name + ")");
  WriteIntAttribute(file_.get(), name, value);
}

void Hdf5File::SetAttribute(const std::string& name, double value) {
  CheckOpen("SetAttribute(" + name + ")");
  WriteDoubleAttribute(file_.get(), name, value);
}

void Hdf5File::WriteText(const std::string& dataset_path, const std::string& text) {
  CheckOpen("WriteText(" + dataset_path + ")");
  WriteStringDataset(file_.get(), dataset_path, text);
}

void Hdf5File::WriteScalar(const std::string& dataset_path, double value, const std::string& units,
                           const std::string& description) {
  CheckOpen("WriteScalar(" + dataset_path + ")");
  WriteDoubleDataset(file_.get(), dataset_path, {value}, /*scalar=*/true, units, description);
}

void Hdf5File::WriteVector(const std::string& dataset_path, const std::vector<double>& values,
                           const std::string& units, const std::string& description) {
  CheckOpen("WriteVector(" + dataset_path + ")");
  WriteDoubleDataset(file_.get(), dataset_path, values, /*scalar=*/false, units, description);
}

Hdf5TimeSeries& Hdf5File::CreateTimeSeries(const std::string& dataset_path, const SignalInfo& info,
                                           const std::string& time_path) {
  CheckOpen("CreateTimeSeries(" + dataset_path + ")");
  series_.push_back(std::make_unique<Hdf5TimeSeries>(file_.get(), dataset_path, info, time_path));
  return *series_.back();
}

void Hdf5File::Flush() {
  CheckOpen("Flush");
  for (auto& s : series_) s->Flush();
  CheckHdf5(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "H5Fflush(" + partial_path_ + ")");
  last_flush_ = std::chrono::steady_clock::now();
  ++num_flushes_;
}

void Hdf5File::MaybeFlush() {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_flush_).count() >= flush_interval_s_) Flush();
}

void Hdf5File::Close(const std::string& status) {
  if (!file_) return;
  SetAttribute("status", status);
  for (auto& s : series_) s->Close();
  CheckHdf5(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "H5Fflush(" + partial_path_ + ")");
  if (!file_.reset()) throw Hdf5Error(Hdf5ErrorMessage("H5Fclose(" + partial_path_ + ")"));
  if (std::rename(partial_path_.c_str(), path_.c_str()) != 0) {
    throw Hdf5Error("cannot rename '" + partial_path_ + "' to '" + path_ +
                    "': " + std::strerror(errno));
  }
}

}  // namespace slung
