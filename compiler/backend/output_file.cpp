// output_file.cpp — backend's error wording around io::WriteFileAtomically.
#include "output_file.h"

#include "atomic_file.h"

namespace bspcsg::backend {

bool WriteOutputFile(const std::string& path, std::string_view data, std::string* error) {
  std::string why;
  if (io::WriteFileAtomically(path, data, &why)) return true;
  if (error) *error = "cannot write '" + path + "': " + why;
  return false;
}

}  // namespace bspcsg::backend
