#pragma once
// Optional results of an element for output (section forces, strains, ...): an element type
// may implement this beside strand::Element; output writers find it with element_results().
#include <span>
#include <string>
#include <vector>

#include "core/api/element.hpp"

namespace strand {

class ElementResults {
 public:
  // Defined in core/api/element_results.cpp: the key function puts the vtable and the type info
  // in the core library, so that core code finds the interface on objects made by plugins.
  virtual ~ElementResults();
  /// Names of the values results() writes, in order (e.g. N, V, M). Constant per object.
  virtual std::vector<std::string> result_names() const = 0;
  /// Writes one value per name for the local vector d (as in ElementEvaluation::d).
  virtual void results(std::span<const double> d, std::span<double> out) const = 0;
};

/// The element's results interface, or nullptr when its type has none.
const ElementResults* element_results(const Element& element);

}  // namespace strand
