#include "hoikit/io/tracking/meshlab_project.h"

#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {
namespace {

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

bool Finite(const Rigid3d& pose) {
  return pose.translation.allFinite() && pose.rotation.coeffs().allFinite();
}

}  // namespace

std::string MeshLabProjectXml(const std::vector<MeshLabLayer>& layers) {
  std::ostringstream out;
  out << "<!DOCTYPE MeshLabDocument>\n<MeshLabProject>\n <MeshGroup>\n";
  for (const MeshLabLayer& layer : layers) {
    if (!Finite(layer.world_from_mesh)) {
      throw Error(ErrorKind::kInternal,
                  "refusing to write a non-finite pose for layer " + layer.label);
    }
    out << "  <MLMesh label=\"" << XmlEscape(layer.label) << "\" filename=\""
        << XmlEscape(layer.filename) << "\" visible=\"" << (layer.visible ? 1 : 0)
        // As MeshLab's own saveMLP writes a layer that is its file's only mesh (its
        // loader reads the file anew for idInFile <= 0).
        << "\" idInFile=\"-1\">\n   <MLMatrix44>\n";
    const Eigen::Matrix4d m = layer.world_from_mesh.ToMatrix4();
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) out << FormatDouble(m(r, c)) << ' ';
      out << '\n';
    }
    out << "</MLMatrix44>\n  </MLMesh>\n";
  }
  out << " </MeshGroup>\n <RasterGroup/>\n</MeshLabProject>\n";
  return out.str();
}

void WriteMeshLabProject(const std::filesystem::path& path,
                         const std::vector<MeshLabLayer>& layers) {
  std::string xml;
  try {
    xml = MeshLabProjectXml(layers);
  } catch (const Error& e) {
    throw Error(e.kind(), e.message(), {path.string()});
  }
  WriteFileAtomic(path, xml);
}

}  // namespace hoikit
