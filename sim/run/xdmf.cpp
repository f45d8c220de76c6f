#include "sim/run/xdmf.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "sim/core/hdf5_file.hpp"
#include "sim/core/output_file.hpp"

namespace pushbelt {
namespace {

std::string dims_text(const std::vector<long long>& dims) {
  std::string s;
  for (std::size_t i = 0; i < dims.size(); ++i) s += (i ? " " : "") + std::to_string(dims[i]);
  return s;
}

// What one growing dataset of results.h5 is, for the XML.
struct Dataset {
  std::string path;            // in the HDF5 file
  std::vector<long long> dims;  // its full shape, records (or rows) first
  std::string number_type;     // "Float" or "Int"
};

// A hyperslab of `rows` rows from row `first` of a dataset: what one time step sees of it.
std::string slab(const std::string& h5, const Dataset& ds, long long first, long long rows) {
  std::vector<long long> start(ds.dims.size(), 0), stride(ds.dims.size(), 1), count = ds.dims;
  start[0] = first;
  count[0] = rows;
  std::vector<long long> result(count.begin(), count.end());
  // One record of a per-record dataset drops its leading axis (the geometry is N x 3).
  if (rows == 1 && result.size() > 1) result.erase(result.begin());
  std::ostringstream o;
  o << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << dims_text(result) << "\" Type=\"HyperSlab\">"
    << "<DataItem Dimensions=\"3 " << ds.dims.size() << "\" Format=\"XML\">" << dims_text(start) << " " << dims_text(stride) << " "
    << dims_text(count) << "</DataItem>"
    << "<DataItem Dimensions=\"" << dims_text(ds.dims) << "\" NumberType=\"" << ds.number_type << "\" Precision=\""
    << (ds.number_type == "Int" ? 4 : 8) << "\" Format=\"HDF\">" << h5 << ":" << ds.path << "</DataItem></DataItem>";
  return o.str();
}

std::string attribute(const std::string& h5, const std::string& name, const Dataset& ds, long long first, long long rows) {
  const std::size_t components = ds.dims.size() > 1 ? std::size_t(ds.dims.back()) : 1;
  const char* type = components == 3 ? "Vector" : components == 1 ? "Scalar" : "Matrix";
  return "<Attribute Name=\"" + name + "\" AttributeType=\"" + type + "\" Center=\"Node\">" + slab(h5, ds, first, rows) + "</Attribute>";
}

}  // namespace

std::string xdmf_text(const std::string& h5_path, const std::string& h5) {
  const H5File f = H5File::open(h5_path, false);
  auto dataset = [&](const std::string& path, const char* type = "Float") { return Dataset{path, f.shape(path), type}; };
  const std::vector<double> times = f.read_doubles("/blocks/time");
  const std::vector<int> first = f.read_ints("/contacts/first_row"), rows = f.read_ints("/contacts/rows");
  const std::vector<double> contact_times = f.read_doubles("/contacts/time");

  std::ostringstream o;
  o << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n<Domain>\n";
  auto time_tag = [](double t) {
    char text[64];
    std::snprintf(text, sizeof text, "<Time Value=\"%.12g\"/>", t);
    return std::string(text);
  };

  // Blocks: one point each, at its centre of mass.
  const Dataset pos = dataset("/blocks/position");
  const long long nb = pos.dims.size() > 1 ? pos.dims[1] : 0;
  const std::vector<std::pair<std::string, Dataset>> block_fields = {
      {"velocity", dataset("/blocks/velocity")},           {"angular_velocity", dataset("/blocks/angular_velocity")},
      {"compression", dataset("/blocks/compression")},     {"running_direction", dataset("/blocks/running_direction")},
      {"radial_direction", dataset("/blocks/radial_direction")}, {"quaternion_wxyz", dataset("/blocks/quaternion")}};
  o << "<Grid Name=\"blocks\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t r = 0; r < times.size(); ++r) {
    o << "<Grid Name=\"blocks\" GridType=\"Uniform\">" << time_tag(times[r]) << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\""
      << nb << "\" NodesPerElement=\"1\"/><Geometry GeometryType=\"XYZ\">" << slab(h5, pos, (long long)r, 1) << "</Geometry>";
    for (const auto& [name, ds] : block_fields) o << attribute(h5, name, ds, (long long)r, 1);
    o << "</Grid>\n";
  }
  o << "</Grid>\n";

  // Ring layers: closed polylines of their nodes (the segments are fixed, the nodes move).
  const Dataset rpos = dataset("/rings/position"), segments = dataset("/rings/segments", "Int");
  const Dataset tension = dataset("/rings/tension"), layer = dataset("/rings/layer", "Int");
  const long long segment_count = segments.dims.empty() ? 0 : segments.dims[0];
  o << "<Grid Name=\"rings\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t r = 0; r < times.size(); ++r) {
    o << "<Grid Name=\"rings\" GridType=\"Uniform\">" << time_tag(times[r]) << "<Topology TopologyType=\"Polyline\" NumberOfElements=\""
      << segment_count << "\" NodesPerElement=\"2\"><DataItem Dimensions=\"" << dims_text(segments.dims)
      << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5 << ":" << segments.path << "</DataItem></Topology>"
      << "<Geometry GeometryType=\"XYZ\">" << slab(h5, rpos, (long long)r, 1) << "</Geometry>" << attribute(h5, "tension", tension, (long long)r, 1)
      << "<Attribute Name=\"layer\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"" << dims_text(layer.dims)
      << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5 << ":" << layer.path << "</DataItem></Attribute></Grid>\n";
  }
  o << "</Grid>\n";

  // Contacts: the rows of each record as points, with their force vectors.
  const Dataset cpos = dataset("/contacts/position");
  const std::vector<std::pair<std::string, Dataset>> contact_fields = {
      {"kind", dataset("/contacts/kind", "Int")},
      {"normal", dataset("/contacts/normal")},
      {"normal_force", dataset("/contacts/normal_force")},
      {"friction_force", dataset("/contacts/friction_force")},
      {"slip_velocity", dataset("/contacts/slip_velocity")},
      {"friction_power", dataset("/contacts/friction_power")},
      {"penetration", dataset("/contacts/penetration")}};
  o << "<Grid Name=\"contacts\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t r = 0; r < contact_times.size() && r < first.size() && r < rows.size(); ++r) {
    if (rows[r] <= 0) continue;  // a record without a closed contact has no points to show
    const long long n = rows[r];
    o << "<Grid Name=\"contacts\" GridType=\"Uniform\">" << time_tag(contact_times[r]) << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\""
      << n << "\" NodesPerElement=\"1\"/><Geometry GeometryType=\"XYZ\">" << slab(h5, cpos, first[r], n) << "</Geometry>";
    for (const auto& [name, ds] : contact_fields) o << attribute(h5, name, ds, first[r], n);
    o << "</Grid>\n";
  }
  o << "</Grid>\n</Domain>\n</Xdmf>\n";
  return o.str();
}

void write_xdmf(const std::string& h5_path, const std::string& xmf_path) {
  const std::string name = std::filesystem::path(h5_path).filename().string();
  atomic_write_file(xmf_path, xdmf_text(h5_path, name));
}

}  // namespace pushbelt
