#include "app/RemedyWording.hpp"

namespace asmplan::app {

std::string commandLineRemedy(Remedy remedy, const std::string& subject) {
  switch (remedy) {
    case Remedy::ListParts:
      return "asmplan parts PRODUCT";
    case Remedy::ExplainSplit:
      return "asmplan explain --split A|B";
    case Remedy::ListBlocking:
      return "asmplan blocking";
    case Remedy::ImportMeshes:
      return "asmplan import " + (subject.empty() ? std::string("MESHES") : subject) + " --out DIR";
  }
  return "";
}

}  // namespace asmplan::app
