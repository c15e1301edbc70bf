#include "walknet/leg_agent/target_net.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "walknet/config_file.hpp"

namespace walknet {

JointAngles TargetNet::target(const JointAngles& rostral_angles) const {
  const Eigen::Vector3d x = (rostral_angles - w_.input_offset).cwiseQuotient(w_.input_scale);
  const Eigen::Vector3d pre = w_.hidden_weights * x + w_.hidden_bias;
  const Eigen::Vector3d hidden = pre.unaryExpr([](double a) { return 1.0 / (1.0 + std::exp(-a)); });
  const Eigen::Vector3d y = w_.output_weights * hidden + w_.output_bias;
  return y.cwiseProduct(w_.output_scale) + w_.output_offset;
}

namespace {

Eigen::Vector3d vector3(const ConfigNode& n) {
  const auto v = n.numbers<3>();
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d matrix3(const ConfigNode& n) {
  const auto rows = n.elements();
  if (rows.size() != 3) n.fail("expected 3 rows of 3 numbers");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) m.row(r) = vector3(rows[r]).transpose();
  return m;
}

void write(std::ostream& out, const char* key, const Eigen::Vector3d& v) {
  out << "    " << key << ": [" << v[0] << ", " << v[1] << ", " << v[2] << "]\n";
}

void write(std::ostream& out, const char* key, const Eigen::Matrix3d& m) {
  out << "    " << key << ":\n";
  for (int r = 0; r < 3; ++r) out << "      - [" << m(r, 0) << ", " << m(r, 1) << ", " << m(r, 2) << "]\n";
}

}  // namespace

TargetNetSet loadTargetNets(const std::string& file) {
  const ConfigNode root = ConfigNode::loadFile(file);
  root.allowOnly({"nets"});
  const ConfigNode nets = root["nets"];
  nets.allowOnly({"L2", "L3", "R2", "R3"});
  TargetNetSet set;
  for (LegId leg : kAllLegs) {
    if (segment(leg) == kFront) continue;
    const ConfigNode n = nets[std::string(name(leg))];
    n.allowOnly({"rostral", "hidden_weights", "hidden_bias", "output_weights", "output_bias", "input_offset",
                 "input_scale", "output_offset", "output_scale"});
    if (n["rostral"].text() != name(*rostral(leg))) n["rostral"].fail("expected " + std::string(name(*rostral(leg))));
    TargetNetWeights w;
    w.hidden_weights = matrix3(n["hidden_weights"]);
    w.hidden_bias = vector3(n["hidden_bias"]);
    w.output_weights = matrix3(n["output_weights"]);
    w.output_bias = vector3(n["output_bias"]);
    w.input_offset = vector3(n["input_offset"]);
    w.input_scale = vector3(n["input_scale"]);
    w.output_offset = vector3(n["output_offset"]);
    w.output_scale = vector3(n["output_scale"]);
    for (int i = 0; i < 3; ++i)
      if (w.input_scale[i] == 0 || w.output_scale[i] == 0) n.fail("a scale of 0 would divide by zero");
    set.for_leg[index(leg)] = TargetNet(w);
  }
  return set;
}

std::string targetNetsToYaml(const std::array<std::optional<TargetNetWeights>, kLegCount>& nets,
                             const std::string& header_comment) {
  std::ostringstream out;
  out << std::setprecision(17);
  std::istringstream comment(header_comment);
  for (std::string line; std::getline(comment, line);) out << "# " << line << "\n";
  out << "nets:\n";
  for (LegId leg : kAllLegs) {
    if (!nets[index(leg)]) continue;
    const TargetNetWeights& w = *nets[index(leg)];
    out << "  " << name(leg) << ":\n    rostral: " << name(*rostral(leg)) << "\n";
    write(out, "input_offset", w.input_offset);
    write(out, "input_scale", w.input_scale);
    write(out, "hidden_weights", w.hidden_weights);
    write(out, "hidden_bias", w.hidden_bias);
    write(out, "output_weights", w.output_weights);
    write(out, "output_bias", w.output_bias);
    write(out, "output_offset", w.output_offset);
    write(out, "output_scale", w.output_scale);
  }
  return out.str();
}

}  // namespace walknet
