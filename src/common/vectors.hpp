// The library's short names of Eigen's fixed-size types, declared once for every source of src/.
// Internal: not installed. A file-local alias (in a file's anonymous namespace or its own
// namespace) would shadow another file's when a unity build puts both in one source (Clang -Wshadow
// under -Werror broke the sanitizer build three times so): sources include this header and, outside
// moorsim::detail, name the aliases by a using-declaration (`using moorsim::detail::Vec3;`), which
// may be repeated in one unity source and declares nothing new.
#pragma once

#include <Eigen/Core>

namespace moorsim::detail {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

}  // namespace moorsim::detail
