#include "xdmf_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "touchdown/io/run_file.hpp"

namespace touchdown::io::detail {

namespace {

void write_attribute(std::ofstream& out, const std::string& hdf5_name, const XdmfFrame& frame,
                     const char* name, bool vector, const char* number_type, int precision) {
  const std::size_t n = frame.particle_count;
  out << fmt::format("        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n", name,
                     vector ? "Vector" : "Scalar");
  out << fmt::format(
      "          <DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" "
      "Format=\"HDF\">{}:/frames/{}/{}</DataItem>\n",
      vector ? fmt::format("{} 3", n) : fmt::format("{}", n), number_type, precision, hdf5_name,
      frame.group, name);
  out << "        </Attribute>\n";
}

void write_bond_attribute(std::ofstream& out, const std::string& hdf5_name, const XdmfFrame& frame,
                          const char* name) {
  out << fmt::format("        <Attribute Name=\"bond_{}\" AttributeType=\"Scalar\" Center=\"Cell\">\n",
                     name);
  out << fmt::format(
      "          <DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" "
      "Format=\"HDF\">{}:/frames/{}/bonds/{}</DataItem>\n",
      frame.bond_count, hdf5_name, frame.group, name);
  out << "        </Attribute>\n";
}

/// The bonds of one frame as lines between particle centres.
void write_bond_grid(std::ofstream& out, const std::string& hdf5_name, const XdmfFrame& f) {
  const std::size_t n = f.particle_count;
  const std::size_t m = f.bond_count;
  out << fmt::format("      <Grid Name=\"{}_bonds\" GridType=\"Uniform\">\n", f.group);
  out << fmt::format("        <Time Value=\"{:.17g}\"/>\n", f.time);
  out << fmt::format(
      "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"{}\" "
      "NodesPerElement=\"2\">\n",
      m);
  out << fmt::format(
      "          <DataItem Dimensions=\"{} 2\" NumberType=\"Int\" Precision=\"8\" "
      "Format=\"HDF\">{}:/frames/{}/bonds/pairs</DataItem>\n",
      m, hdf5_name, f.group);
  out << "        </Topology>\n";
  out << "        <Geometry GeometryType=\"XYZ\">\n";
  out << fmt::format(
      "          <DataItem Dimensions=\"{} 3\" NumberType=\"Float\" Precision=\"8\" "
      "Format=\"HDF\">{}:/frames/{}/position</DataItem>\n",
      n, hdf5_name, f.group);
  out << "        </Geometry>\n";
  for (const char* name : {"normal_force", "force_magnitude", "moment_magnitude", "tensile_stress",
                           "shear_stress"}) {
    write_bond_attribute(out, hdf5_name, f, name);
  }
  out << "      </Grid>\n";
}

/// One mesh of one frame: triangles (or beam lines) on the mesh's own vertices, cell data.
void write_mesh_grid(std::ofstream& out, const std::string& hdf5_name, const XdmfFrame& f,
                     const XdmfMesh& m) {
  const std::string path = fmt::format("{}:/frames/{}/{}", hdf5_name, f.group, m.group);
  out << fmt::format("      <Grid Name=\"{}_{}\" GridType=\"Uniform\">\n", f.group, m.name);
  out << fmt::format("        <Time Value=\"{:.17g}\"/>\n", f.time);
  const int nodes = m.triangles ? 3 : 2;
  out << fmt::format(
      "        <Topology TopologyType=\"{}\" NumberOfElements=\"{}\" NodesPerElement=\"{}\">\n",
      m.triangles ? "Triangle" : "Polyline", m.cell_count, nodes);
  out << fmt::format(
      "          <DataItem Dimensions=\"{} {}\" NumberType=\"Int\" Precision=\"8\" "
      "Format=\"HDF\">{}/{}</DataItem>\n",
      m.cell_count, nodes, path, m.triangles ? "triangles" : "segments");
  out << "        </Topology>\n";
  out << "        <Geometry GeometryType=\"XYZ\">\n";
  out << fmt::format(
      "          <DataItem Dimensions=\"{} 3\" NumberType=\"Float\" Precision=\"8\" "
      "Format=\"HDF\">{}/vertices</DataItem>\n",
      m.vertex_count, path);
  out << "        </Geometry>\n";
  const auto cell_attribute = [&](const char* name, const char* type, int precision) {
    out << fmt::format("        <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Cell\">\n",
                       name);
    out << fmt::format(
        "          <DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" "
        "Format=\"HDF\">{}/{}</DataItem>\n",
        m.cell_count, type, precision, path, name);
    out << "        </Attribute>\n";
  };
  cell_attribute("mesh_id", "Int", 4);
  cell_attribute("body", "Int", 4);
  if (m.has_von_mises) cell_attribute("von_mises", "Float", 8);
  out << "      </Grid>\n";
}

}  // namespace

void write_xdmf(const std::filesystem::path& path, const std::string& hdf5_name,
                const std::vector<XdmfFrame>& frames) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) throw OutputError(fmt::format("cannot create {}", temporary.string()));
    out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
    out << "<Xdmf Version=\"3.0\">\n  <Domain>\n";
    out << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const XdmfFrame& f : frames) {
      const std::size_t n = f.particle_count;
      out << fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", f.group);
      out << fmt::format("        <Time Value=\"{:.17g}\"/>\n", f.time);
      // One vertex cell per particle; the connectivity is the id dataset (0 .. N-1). Without
      // it ParaView's XDMF3 readers make points but no cells, and nothing is drawn.
      out << fmt::format(
          "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" "
          "NodesPerElement=\"1\">\n",
          n);
      out << fmt::format(
          "          <DataItem Dimensions=\"{} 1\" NumberType=\"Int\" Precision=\"8\" "
          "Format=\"HDF\">{}:/frames/{}/id</DataItem>\n",
          n, hdf5_name, f.group);
      out << "        </Topology>\n";
      out << "        <Geometry GeometryType=\"XYZ\">\n";
      out << fmt::format(
          "          <DataItem Dimensions=\"{} 3\" NumberType=\"Float\" Precision=\"8\" "
          "Format=\"HDF\">{}:/frames/{}/position</DataItem>\n",
          n, hdf5_name, f.group);
      out << "        </Geometry>\n";
      write_attribute(out, hdf5_name, f, "radius", false, "Float", 8);
      write_attribute(out, hdf5_name, f, "id", false, "Int", 8);
      write_attribute(out, hdf5_name, f, "material", false, "Int", 4);
      if (f.fields.velocity) write_attribute(out, hdf5_name, f, "velocity", true, "Float", 8);
      if (f.fields.angular_velocity) {
        write_attribute(out, hdf5_name, f, "angular_velocity", true, "Float", 8);
      }
      if (f.fields.force) write_attribute(out, hdf5_name, f, "force", true, "Float", 8);
      if (f.fields.torque) write_attribute(out, hdf5_name, f, "torque", true, "Float", 8);
      if (f.has_clumps) {
        // Colour the members by their clump in ParaView (-1: free spheres).
        out << "        <Attribute Name=\"clump\" AttributeType=\"Scalar\" Center=\"Node\">\n";
        out << fmt::format(
            "          <DataItem Dimensions=\"{}\" NumberType=\"Int\" Precision=\"4\" "
            "Format=\"HDF\">{}:/frames/{}/clumps/member_clump</DataItem>\n",
            n, hdf5_name, f.group);
        out << "        </Attribute>\n";
      }
      out << "      </Grid>\n";
    }
    out << "    </Grid>\n";
    bool any_bonds = false;
    for (const XdmfFrame& f : frames) any_bonds |= f.has_bonds;
    if (any_bonds) {
      out << "    <Grid Name=\"bonds\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (const XdmfFrame& f : frames) {
        if (f.has_bonds) write_bond_grid(out, hdf5_name, f);
      }
      out << "    </Grid>\n";
    }
    // One temporal collection per mesh name, in the order the names first appear.
    std::vector<std::string> mesh_names;
    for (const XdmfFrame& f : frames) {
      for (const XdmfMesh& m : f.meshes) {
        if (std::find(mesh_names.begin(), mesh_names.end(), m.name) == mesh_names.end()) {
          mesh_names.push_back(m.name);
        }
      }
    }
    for (const std::string& name : mesh_names) {
      out << fmt::format(
          "    <Grid Name=\"mesh_{}\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", name);
      for (const XdmfFrame& f : frames) {
        for (const XdmfMesh& m : f.meshes) {
          if (m.name == name) write_mesh_grid(out, hdf5_name, f, m);
        }
      }
      out << "    </Grid>\n";
    }
    out << "  </Domain>\n</Xdmf>\n";
    out.flush();
    if (!out) throw OutputError(fmt::format("cannot write {}", temporary.string()));
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    throw OutputError(
        fmt::format("cannot rename {} to {}: {}", temporary.string(), path.string(), ec.message()));
  }
}

}  // namespace touchdown::io::detail
