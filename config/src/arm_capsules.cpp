#include "ramo/config/arm_capsules.hpp"

#include "ramo/config/yaml_reader.hpp"

namespace ramo::config {

std::vector<ArmCapsule> loadArmCapsules(const std::string& file, const ChainDescription& chain) {
  const YAML::Node root = loadYamlFile(file);
  const YamlReader r(file);
  if (!root.IsMap()) r.fail(root, "expected a map with 'capsules'");
  r.allowKeys(root, {"capsules"}, "arm model");
  const YAML::Node list = r.required(root, "capsules", "arm model");
  if (!list.IsSequence() || list.size() == 0) r.fail(list, "capsules: a non-empty list of {link, from, to, radius}");
  std::vector<ArmCapsule> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string w = "capsules[" + std::to_string(i) + "]";
    const YAML::Node n = list[i];
    r.allowKeys(n, {"link", "from", "to", "radius"}, w);
    ArmCapsule c;
    c.link = r.text(r.required(n, "link", w), w + ".link");
    const LinkDescription* link = nullptr;
    for (const LinkDescription& l : chain.links) {
      if (l.name == c.link) link = &l;
    }
    if (link == nullptr) r.fail(n["link"], w + ".link: '" + c.link + "' is not a link between " + chain.base_link + " and " + chain.tip_link);
    const YAML::Node from = r.required(n, "from", w), to = r.required(n, "to", w);
    const std::vector<double> pa = r.numbers(from, 3, w + ".from (m, link frame)");
    const std::vector<double> pb = r.numbers(to, 3, w + ".to (m, link frame)");
    r.allWithin(from, pa, w + ".from (m)", -2.0, 2.0, "a link part within 2 m of its link frame");
    r.allWithin(to, pb, w + ".to (m)", -2.0, 2.0, "a link part within 2 m of its link frame");
    c.radius = r.within(r.required(n, "radius", w), w + ".radius (m)", 0.001, 0.5, "an arm link is mm .. 0.5 m thick");
    c.body = link->body;
    c.a = link->offset * Vec3(pa[0], pa[1], pa[2]);
    c.b = link->offset * Vec3(pb[0], pb[1], pb[2]);
    out.push_back(c);
  }
  return out;
}

}  // namespace ramo::config
