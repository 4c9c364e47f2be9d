#include "material_json.hpp"

namespace cellbreak::meshes {

json_format::Ordered material_json(const Material& m) {
  json_format::Ordered j;
  j["law"] = m.law;
  j["cn"] = m.cn;
  j["ct"] = m.ct;
  j["gamma"] = m.gamma;
  j["mu"] = m.mu;
  j["density"] = m.density;
  j["young"] = m.young;
  j["poisson"] = m.poisson;
  return j;
}

Material read_material(const json_format::Object& m) {
  Material material;
  material.law = m.string("law");
  material.cn = m.number("cn");
  material.ct = m.number("ct");
  material.gamma = m.number("gamma");
  material.mu = m.number("mu");
  material.density = m.number("density");
  material.young = m.number("young");
  material.poisson = m.number("poisson");
  return material;
}

}  // namespace cellbreak::meshes
