#include "core/api/conserving_element.hpp"

namespace strand {

ConservingElement::~ConservingElement() = default;

const ConservingElement* conserving_element(const Element& element) {
  return dynamic_cast<const ConservingElement*>(&element);
}

}  // namespace strand
