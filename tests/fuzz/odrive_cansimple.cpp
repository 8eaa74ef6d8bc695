// ODrive CANSimple: every message the codec knows, for every node id. Property: an accepted
// frame re-encodes to a frame that decodes to the same message (decode -> encode -> decode);
// a driver -> master response re-encodes to the very frame (8 bytes, every byte a field).
#include "firmware/protocol/odrive_cansimple.hpp"
#include "fuzz_input.hpp"

using namespace twip;
namespace od = twip::protocol::odrive;

namespace {

template <typename Msg, typename Decode, typename Same>
void round_trip(const hal::CanFrame& f, uint8_t node, Decode decode, Same same, bool canonical) {
  const auto first = decode(f, node);
  if (!first.ok()) return;
  const hal::CanFrame again = od::encode(node, first.value);
  const auto second = decode(again, node);
  TWIP_FUZZ_CHECK(second.ok());
  TWIP_FUZZ_CHECK(same(first.value, second.value));
  if (canonical) TWIP_FUZZ_CHECK(again == f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  const hal::CanFrame f = in.frame();
  const uint8_t node = od::node_of(f.id);
  for (const od::Generation g : {od::Generation::k05, od::Generation::k06}) {
    const auto first = od::decode_heartbeat(f, node, g);
    if (!first.ok()) continue;
    const auto second = od::decode_heartbeat(od::encode(node, first.value, g), node, g);
    TWIP_FUZZ_CHECK(second.ok());
    const od::Heartbeat& a = first.value;
    const od::Heartbeat& b = second.value;
    TWIP_FUZZ_CHECK(a.axis_error == b.axis_error && a.axis_state == b.axis_state &&
                    a.procedure_result == b.procedure_result && a.motor_error == b.motor_error &&
                    a.encoder_error == b.encoder_error && a.controller_error == b.controller_error &&
                    a.trajectory_done == b.trajectory_done);
  }
  round_trip<od::Estop>(f, node, od::decode_estop, [](const od::Estop&, const od::Estop&) { return true; }, false);
  round_trip<od::SetAxisState>(f, node, od::decode_set_axis_state,
                               [](const od::SetAxisState& a, const od::SetAxisState& b) { return a.requested == b.requested; },
                               false);
  round_trip<od::EncoderEstimates>(f, node, od::decode_encoder_estimates,
                                   [](const od::EncoderEstimates& a, const od::EncoderEstimates& b) {
                                     return a.pos_turns == b.pos_turns && a.vel_turns_per_s == b.vel_turns_per_s;
                                   }, true);
  round_trip<od::EncoderCount>(f, node, od::decode_encoder_count,
                               [](const od::EncoderCount& a, const od::EncoderCount& b) {
                                 return a.shadow_count == b.shadow_count && a.count_in_cpr == b.count_in_cpr;
                               }, true);
  round_trip<od::SetControllerMode>(f, node, od::decode_set_controller_mode,
                                    [](const od::SetControllerMode& a, const od::SetControllerMode& b) {
                                      return a.control_mode == b.control_mode && a.input_mode == b.input_mode;
                                    }, true);
  round_trip<od::SetInputTorque>(f, node, od::decode_set_input_torque,
                                 [](const od::SetInputTorque& a, const od::SetInputTorque& b) {
                                   return a.torque_nm == b.torque_nm;
                                 }, false);
  // A frame of another node never decodes as this node's.
  const uint8_t other = static_cast<uint8_t>((node + 1) & od::kMaxNodeId);
  TWIP_FUZZ_CHECK(!od::decode_heartbeat(f, other, od::Generation::k06).ok() && !od::decode_encoder_count(f, other).ok());
  return 0;
}
