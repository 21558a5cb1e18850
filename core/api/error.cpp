#include "core/api/error.hpp"

namespace strand {

Error::~Error() = default;

}  // namespace strand
