#include "hdf5_reader.h"

#include <algorithm>

#include "hdf5_attributes.h"

namespace slung {

namespace {

herr_t CollectObject(hid_t /*root*/, const char* name, const H5O_info_t* info, void* data) {
  if (std::string(name) == ".") return 0;
  auto* out = static_cast<std::vector<Hdf5Reader::Object>*>(data);
  out->push_back({"/" + std::string(name), info->type == H5O_TYPE_DATASET});
  return 0;
}

herr_t CollectAttributeName(hid_t /*object*/, const char* name, const H5A_info_t* /*info*/,
                            void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

}  // namespace

Hdf5Reader::Hdf5Reader(const std::string& path) : path_(path) {
  SilenceHdf5ErrorPrinting();
  // No file lock: a reader must be able to look into the .partial file of a
  // run that is still writing it (it sees the data flushed so far).
  Hdf5Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate(file access)");
  CheckHdf5(H5Pset_file_locking(fapl.get(), false, true), "H5Pset_file_locking");
  file_ = Hdf5Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose,
                     "cannot open HDF5 file '" + path + "'");
}

std::vector<Hdf5Reader::Object> Hdf5Reader::ListObjects() const {
  std::vector<Object> objects;
  CheckHdf5(H5Ovisit(file_.get(), H5_INDEX_NAME, H5_ITER_INC, CollectObject, &objects),
            "H5Ovisit(" + path_ + ")");
  return objects;
}

bool Hdf5Reader::Exists(const std::string& object_path) const {
  if (object_path == "/") return true;
  // Check each prefix: H5Lexists fails (rather than returning false) when an
  // intermediate group is missing.
  size_t pos = 0;
  while ((pos = object_path.find('/', pos + 1)) != std::string::npos) {
    if (H5Lexists(file_.get(), object_path.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
  }
  const bool exists = H5Lexists(file_.get(), object_path.c_str(), H5P_DEFAULT) > 0;
  H5Eclear2(H5E_DEFAULT);
  return exists;
}

bool Hdf5Reader::IsDataset(const std::string& object_path) const {
  if (!Exists(object_path)) return false;
  H5O_info_t info;
  CheckHdf5(H5Oget_info_by_name(file_.get(), object_path.c_str(), &info, H5P_DEFAULT),
            "H5Oget_info_by_name(" + object_path + ")");
  return info.type == H5O_TYPE_DATASET;
}

Hdf5Handle Hdf5Reader::OpenObject(const std::string& object_path) const {
  if (!Exists(object_path)) {
    throw Hdf5Error("'" + path_ + "' has no object '" + object_path + "'");
  }
  return Hdf5Handle(H5Oopen(file_.get(), object_path.c_str(), H5P_DEFAULT), H5Oclose,
                    "H5Oopen(" + object_path + ")");
}

std::optional<std::string> Hdf5Reader::Attribute(const std::string& object_path,
                                                 const std::string& name) const {
  Hdf5Handle object = OpenObject(object_path);
  return ReadAttributeAsString(object.get(), name);
}

std::vector<std::string> Hdf5Reader::AttributeNames(const std::string& object_path) const {
  Hdf5Handle object = OpenObject(object_path);
  std::vector<std::string> names;
  hsize_t index = 0;
  CheckHdf5(H5Aiterate2(object.get(), H5_INDEX_NAME, H5_ITER_INC, &index, CollectAttributeName,
                        &names),
            "H5Aiterate2(" + object_path + ")");
  return names;
}

std::vector<std::uint64_t> Hdf5Reader::Shape(const std::string& dataset_path) const {
  Hdf5Handle dataset(H5Dopen2(file_.get(), dataset_path.c_str(), H5P_DEFAULT), H5Dclose,
                     "H5Dopen2(" + dataset_path + ")");
  Hdf5Handle space(H5Dget_space(dataset.get()), H5Sclose, "H5Dget_space(" + dataset_path + ")");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) throw Hdf5Error(Hdf5ErrorMessage("H5Sget_simple_extent_ndims(" + dataset_path + ")"));
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return std::vector<std::uint64_t>(dims.begin(), dims.end());
}

std::string Hdf5Reader::TypeName(const std::string& dataset_path) const {
  Hdf5Handle dataset(H5Dopen2(file_.get(), dataset_path.c_str(), H5P_DEFAULT), H5Dclose,
                     "H5Dopen2(" + dataset_path + ")");
  Hdf5Handle type(H5Dget_type(dataset.get()), H5Tclose, "H5Dget_type(" + dataset_path + ")");
  const std::string bits = std::to_string(8 * H5Tget_size(type.get()));
  switch (H5Tget_class(type.get())) {
    case H5T_FLOAT: return "float" + bits;
    case H5T_INTEGER: return "int" + bits;
    case H5T_STRING: return "string";
    default: return "other";
  }
}

std::vector<double> Hdf5Reader::ReadDoubles(const std::string& dataset_path) const {
  Hdf5Handle dataset(H5Dopen2(file_.get(), dataset_path.c_str(), H5P_DEFAULT), H5Dclose,
                     "H5Dopen2(" + dataset_path + ")");
  std::uint64_t n = 1;
  for (std::uint64_t d : Shape(dataset_path)) n *= d;
  std::vector<double> values(static_cast<size_t>(n));
  if (n > 0) {
    CheckHdf5(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                      values.data()),
              "H5Dread(" + dataset_path + ")");
  }
  return values;
}

std::string Hdf5Reader::ReadText(const std::string& dataset_path) const {
  return ReadStringDataset(file_.get(), dataset_path);
}

}  // namespace slung
