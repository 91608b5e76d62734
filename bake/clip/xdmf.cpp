// The XDMF 3 sidecar (clip.xmf) that lets ParaView open a clip's trajectories as polylines.
//
// Written for ParaView's default Xdmf3 reader, which (DESIGN.md, "Facts checked") ignores
// HyperSlab DataItems and needs explicit Polyline connectivity: every frame's geometry points at
// its own plain [P, 3] dataset /frames/by_index/NNNNNN (an HDF5 virtual view of one row of
// /frames/positions) and the topology at /topology/connectivity.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "atlas/diagnostics.hpp"
#include "bake/clip/clip_io.hpp"

namespace np::clip {
namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

void write_xdmf(const std::filesystem::path& xmf_path, const std::string& h5_file_name, const ClipHeader& header,
                const std::vector<double>& time_s) {
  const int strands = static_cast<int>(header.strand_offsets.size()) - 1;
  const int masses = header.mass_count();
  const int per_strand = uniform_strand_masses(header.strand_offsets);
  const std::string h5 = xml_escape(h5_file_name);
  const std::size_t conn = polyline_connectivity(header.strand_offsets).size();

  std::ostringstream topo;
  if (per_strand > 0) {
    topo << "      <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << strands << "\" NodesPerElement=\""
         << per_strand << "\">\n"
         << "        <DataItem Dimensions=\"" << strands << ' ' << per_strand
         << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5 << ":/topology/connectivity</DataItem>\n";
  } else {
    topo << "      <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << strands << "\">\n"
         << "        <DataItem Dimensions=\"" << conn << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5
         << ":/topology/connectivity</DataItem>\n";
  }
  topo << "      </Topology>\n";

  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!-- noodlepan clip: open this file in ParaView (Xdmf3 reader). Polylines = noodles. -->\n"
    << "<Xdmf Version=\"3.0\">\n  <Domain>\n"
    << "    <Grid Name=\"noodles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  char name[32];
  char time[40];
  for (std::size_t f = 0; f < time_s.size(); ++f) {
    std::snprintf(name, sizeof name, "%06zu", f);
    std::snprintf(time, sizeof time, "%.17g", time_s[f]);
    x << "    <Grid Name=\"frame_" << name << "\" GridType=\"Uniform\">\n"
      << "      <Time Value=\"" << time << "\"/>\n"
      << topo.str() << "      <Geometry GeometryType=\"XYZ\">\n"
      << "        <DataItem Dimensions=\"" << masses << " 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">"
      << h5 << ":/frames/by_index/" << name << "</DataItem>\n"
      << "      </Geometry>\n    </Grid>\n";
  }
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";

  std::ofstream out(xmf_path, std::ios::binary | std::ios::trunc);
  out << x.str();
  out.close();
  if (!out) {
    fail_io(xmf_path.string(), "cannot write the XDMF sidecar", "check free disk space and permissions");
  }
}

}  // namespace np::clip
