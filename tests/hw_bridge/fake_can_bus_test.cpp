// The in-process CAN network behaves like a SocketCAN bus: no echo to the sender, id
// filters, error frames always delivered, failing sends.
#include <gtest/gtest.h>

#include "walknet/actuator/fake_can_bus.hpp"

namespace walknet {
namespace {

CanFrame frame(std::uint32_t id) {
  CanFrame f;
  f.id = id;
  f.length = 1;
  f.data[0] = 0xAB;
  return f;
}

TEST(FakeCan, FramesReachTheOtherEndpointsThroughTheirFilters) {
  FakeCanNetwork net("can0");
  auto& a = net.endpoint();
  auto& b = net.endpoint();
  auto& c = net.endpoint();
  c.setFilters({{0x000, 0x7FF}});
  EXPECT_TRUE(a.send(frame(0x001)));
  EXPECT_TRUE(a.send(frame(0x000)));
  std::vector<CanFrame> got;
  EXPECT_EQ(a.receive(got), 0u) << "no echo to the sender";
  EXPECT_EQ(b.receive(got), 2u);
  got.clear();
  EXPECT_EQ(c.receive(got), 1u);
  EXPECT_EQ(got[0].id, 0u);
  EXPECT_EQ(toString(got[0]), "000#AB");
  EXPECT_EQ(net.log().size(), 2u);
}

TEST(FakeCan, ErrorFramesPassEveryFilterAndSendsCanFail) {
  FakeCanNetwork net("can0");
  auto& a = net.endpoint();
  a.setFilters({});
  CanFrame err;
  err.error = true;
  err.error_class = can_error::kBusOff | can_error::kController;
  net.inject(err);
  std::vector<CanFrame> got;
  ASSERT_EQ(a.receive(got), 1u);
  EXPECT_TRUE(got[0].error);
  EXPECT_EQ(can_error::describe(got[0].error_class), "controller problem, bus off");
  net.setSendFails(true);
  EXPECT_FALSE(a.send(frame(1)));
  EXPECT_TRUE(net.log().empty());
}

}  // namespace
}  // namespace walknet
