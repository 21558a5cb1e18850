#include "core/api/element_results.hpp"

namespace strand {

ElementResults::~ElementResults() = default;

const ElementResults* element_results(const Element& element) {
  return dynamic_cast<const ElementResults*>(&element);
}

}  // namespace strand
