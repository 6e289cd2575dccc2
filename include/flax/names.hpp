#pragma once
// Natural order of names, shared by everything that lists tasks or objects in order.
#include <string_view>

namespace flax {

// "a2" < "a10": digit runs compare by value (equal values: fewer leading zeros first),
// everything else byte-wise. A strict total order.
bool natural_less(std::string_view a, std::string_view b);

}  // namespace flax
