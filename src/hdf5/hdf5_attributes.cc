#include "hdf5_attributes.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "hdf5_handle.h"

namespace slung {

namespace {

Hdf5Handle VariableLengthUtf8Type() {
  Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy(string type)");
  CheckHdf5(H5Tset_size(type.get(), H5T_VARIABLE), "H5Tset_size(variable)");
  CheckHdf5(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset(UTF-8)");
  return type;
}

Hdf5Handle ScalarSpace() { return Hdf5Handle(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate(scalar)"); }

Hdf5Handle CreateAttribute(hid_t object, const std::string& name, hid_t type) {
  const htri_t exists = H5Aexists(object, name.c_str());
  if (exists > 0) CheckHdf5(H5Adelete(object, name.c_str()), "H5Adelete(" + name + ")");
  Hdf5Handle space = ScalarSpace();
  return Hdf5Handle(H5Acreate2(object, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                    H5Aclose, "H5Acreate2(" + name + ")");
}

// Reads a string value from an attribute or dataset of string type `type`.
template <class ReadFn>
std::string ReadString(hid_t type, ReadFn read) {
  if (H5Tis_variable_str(type) > 0) {
    Hdf5Handle mem = VariableLengthUtf8Type();
    char* buffer = nullptr;
    CheckHdf5(read(mem.get(), &buffer), "reading variable-length string");
    std::string value = buffer != nullptr ? buffer : "";
    Hdf5Handle space = ScalarSpace();
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, &buffer);
    return value;
  }
  const size_t size = H5Tget_size(type);
  Hdf5Handle mem(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy(string type)");
  CheckHdf5(H5Tset_size(mem.get(), size + 1), "H5Tset_size");
  std::vector<char> buffer(size + 1, '\0');
  CheckHdf5(read(mem.get(), buffer.data()), "reading fixed-length string");
  return std::string(buffer.data());
}

}  // namespace

void WriteStringAttribute(hid_t object, const std::string& name, const std::string& value) {
  Hdf5Handle type = VariableLengthUtf8Type();
  Hdf5Handle attribute = CreateAttribute(object, name, type.get());
  const char* data = value.c_str();
  CheckHdf5(H5Awrite(attribute.get(), type.get(), &data), "H5Awrite(" + name + ")");
}

void WriteIntAttribute(hid_t object, const std::string& name, std::int64_t value) {
  Hdf5Handle attribute = CreateAttribute(object, name, H5T_STD_I64LE);
  CheckHdf5(H5Awrite(attribute.get(), H5T_NATIVE_INT64, &value), "H5Awrite(" + name + ")");
}

void WriteDoubleAttribute(hid_t object, const std::string& name, double value) {
  Hdf5Handle attribute = CreateAttribute(object, name, H5T_IEEE_F64LE);
  CheckHdf5(H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, &value), "H5Awrite(" + name + ")");
}

std::optional<std::string> ReadAttributeAsString(hid_t object, const std::string& name) {
  if (H5Aexists(object, name.c_str()) <= 0) return std::nullopt;
  Hdf5Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose,
                       "H5Aopen(" + name + ")");
  Hdf5Handle type(H5Aget_type(attribute.get()), H5Tclose, "H5Aget_type(" + name + ")");
  Hdf5Handle space(H5Aget_space(attribute.get()), H5Sclose, "H5Aget_space(" + name + ")");
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  switch (H5Tget_class(type.get())) {
    case H5T_STRING:
      if (count != 1) return "<string array of " + std::to_string(count) + ">";
      return ReadString(type.get(), [&](hid_t mem, void* buffer) {
        return H5Aread(attribute.get(), mem, buffer);
      });
    case H5T_INTEGER: {
      std::vector<long long> values(static_cast<size_t>(count));
      CheckHdf5(H5Aread(attribute.get(), H5T_NATIVE_LLONG, values.data()), "H5Aread(" + name + ")");
      std::ostringstream out;
      for (size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
      return out.str();
    }
    case H5T_FLOAT: {
      std::vector<double> values(static_cast<size_t>(count));
      CheckHdf5(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, values.data()), "H5Aread(" + name + ")");
      std::ostringstream out;
      out.precision(17);
      for (size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
      return out.str();
    }
    default:
      return "<unsupported attribute type>";
  }
}

void WriteStringDataset(hid_t file, const std::string& path, const std::string& text) {
  Hdf5Handle type = VariableLengthUtf8Type();
  Hdf5Handle space = ScalarSpace();
  Hdf5Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "H5Pcreate(link create)");
  CheckHdf5(H5Pset_create_intermediate_group(lcpl.get(), 1), "H5Pset_create_intermediate_group");
  Hdf5Handle dataset(H5Dcreate2(file, path.c_str(), type.get(), space.get(), lcpl.get(),
                                H5P_DEFAULT, H5P_DEFAULT),
                     H5Dclose, "H5Dcreate2(" + path + ")");
  const char* data = text.c_str();
  CheckHdf5(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &data),
            "H5Dwrite(" + path + ")");
}

std::string ReadStringDataset(hid_t file, const std::string& path) {
  Hdf5Handle dataset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2(" + path + ")");
  Hdf5Handle type(H5Dget_type(dataset.get()), H5Tclose, "H5Dget_type(" + path + ")");
  if (H5Tget_class(type.get()) != H5T_STRING) {
    throw Hdf5Error("dataset '" + path + "' is not a string dataset");
  }
  return ReadString(type.get(), [&](hid_t mem, void* buffer) {
    return H5Dread(dataset.get(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  });
}

void WriteDoubleDataset(hid_t file, const std::string& path, const std::vector<double>& values,
                        bool scalar, const std::string& units, const std::string& description) {
  const hsize_t size = values.size();
  Hdf5Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &size, nullptr), H5Sclose,
                   "H5Screate(" + path + ")");
  Hdf5Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "H5Pcreate(link create)");
  CheckHdf5(H5Pset_create_intermediate_group(lcpl.get(), 1), "H5Pset_create_intermediate_group");
  Hdf5Handle dataset(H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(),
                                H5P_DEFAULT, H5P_DEFAULT),
                     H5Dclose, "H5Dcreate2(" + path + ")");
  if (!values.empty()) {
    CheckHdf5(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              "H5Dwrite(" + path + ")");
  }
  WriteStringAttribute(dataset.get(), "units", units);
  WriteStringAttribute(dataset.get(), "description", description);
}

}  // namespace slung
