#pragma once

// Numbers as text for result files. Both forms give equal bytes for equal values on every
// platform, so result files compare byte for byte.

#include <string>
#include <vector>

namespace sfnn {

// Shortest decimal text that reads back as the same double (YAML spelling of inf and nan:
// .inf, -.inf, .nan); -0 is written 0.
std::string format_double(double value);

// `digits` significant digits, as printf's %g, for messages and tables people read (nan and inf
// as printf spells them); -0 is written 0.
std::string format_number(double value, int digits = 6);

// format_number for CSV cells: "" for NaN, so an absent value is an empty cell.
std::string format_significant(double value, int digits = 6);

// `digits` digits after the point, as printf's %.*f, for report tables; "" for NaN.
std::string format_fixed(double value, int digits);

// "a, b, c": names for messages.
std::string join(const std::vector<std::string>& items);
// Splits on `by`, keeping empty fields (a trailing separator gives a last empty one).
std::vector<std::string> split(const std::string& text, char by);

}  // namespace sfnn
