#include "firmware/model/robot_params.hpp"

namespace twip {

// The firmware's instantiations live here once, so the float model is compiled in one place.
template struct RobotParamsT<float>;
template struct InertiaTermsT<float>;
template struct YawTermsT<float>;

}  // namespace twip
