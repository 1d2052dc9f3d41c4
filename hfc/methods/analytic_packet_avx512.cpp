// AnalyticPacket's lanes built for AVX512 (analytic_packet_lanes.h; chosen at run time in
// analytic_packet.cpp).
#include "hfc/methods/analytic_packet_lanes.h"

namespace hfc::analytic_packet {
void intersectAvx512(const Model& m, Lanes& lanes, bool seekExit) {
  intersectLanes(m, lanes, seekExit);
}
}  // namespace hfc::analytic_packet
