// The pieces of `wbp serve` that need no network: the checked decoder says what is wrong with
// a message, the model cache loads a model once per content and again when its file changes,
// and PlanPublisher publishes a plan with its check (on an in-process memq:// bus).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <sstream>
#include <string>

#include "messaging/decode_message.h"
#include "messaging/plan_messages.h"
#include "messaging/plan_publisher.h"
#include "messaging/receiving_url.h"
#include "planning/model_cache.h"
#include "planning/plan_io.h"
#include "tests/planning/synthetic_plans.h"
#include "wbp/lcmt_wbp_cancel.hpp"
#include "wbp/lcmt_wbp_plan_request.hpp"

namespace wbp {
namespace {

namespace fs = std::filesystem;

std::string Encode(const lcmt_wbp_plan_request& r) {
  std::string bytes(r.getEncodedSize(), '\0');
  r.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

lcmt_wbp_plan_request SomeRequest() {
  lcmt_wbp_plan_request r{};
  r.utime = 1;
  r.request_id = "id-1";
  r.client_name = "test";
  r.kind = lcmt_wbp_plan_request::KIND_IK;
  r.spec_yaml = "model: a.urdf\n";
  r.tolerance = 1e-6;
  r.max_seconds = 2;
  r.deadline_seconds = 0;
  return r;
}

// The receiving clients' URL asks for a 4 MiB UDP receive buffer (a trot's result and plan
// arrive together, ~320 kB, over Linux's default 212992 bytes), keeps a size the user set and
// leaves other providers alone.
TEST(ReceivingLcmUrl, AsksForALargeReceiveBuffer) {
  const char* saved = std::getenv("LCM_DEFAULT_URL");
  const std::string saved_value = saved ? saved : "";
  unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(ReceivingLcmUrl(""), "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304");
  setenv("LCM_DEFAULT_URL", "udpm://239.255.76.68:7668", 1);
  EXPECT_EQ(ReceivingLcmUrl(""), "udpm://239.255.76.68:7668?recv_buf_size=4194304");
  EXPECT_EQ(ReceivingLcmUrl("udpm://239.255.76.67:7667?ttl=1&recv_buf_size=100000"),
            "udpm://239.255.76.67:7667?ttl=1&recv_buf_size=100000");
  EXPECT_EQ(ReceivingLcmUrl("memq://"), "memq://");
  EXPECT_EQ(ReceivingLcmUrl("file:///tmp/x.log?mode=r"), "file:///tmp/x.log?mode=r");
  if (saved) {
    setenv("LCM_DEFAULT_URL", saved_value.c_str(), 1);
  } else {
    unsetenv("LCM_DEFAULT_URL");
  }
}

TEST(DecodeMessage, DecodesAGoodMessage) {
  const std::string bytes = Encode(SomeRequest());
  lcmt_wbp_plan_request out{};
  EXPECT_EQ(DecodeMessage(bytes.data(), bytes.size(), 0, "req", &out), "");
  EXPECT_EQ(out.request_id, "id-1");
  EXPECT_EQ(out.spec_yaml, "model: a.urdf\n");
  EXPECT_EQ(out.tolerance, 1e-6);
}

TEST(DecodeMessage, NamesWhatIsWrong) {
  const std::string bytes = Encode(SomeRequest());
  lcmt_wbp_plan_request out{};
  EXPECT_EQ(DecodeMessage(bytes.data(), bytes.size(), 16, "req", &out),
            "oversized: " + std::to_string(bytes.size()) + " bytes > limit 16");
  EXPECT_NE(DecodeMessage(bytes.data(), 5, 0, "req", &out).find("truncated: 5 bytes"),
            std::string::npos);
  EXPECT_NE(DecodeMessage(bytes.data(), bytes.size() - 3, 0, "req", &out)
                .find("truncated or malformed req"),
            std::string::npos);
  const std::string longer = bytes + "xyz";
  EXPECT_EQ(DecodeMessage(longer.data(), longer.size(), 0, "req", &out),
            "malformed req: 3 bytes after the message");
  // A cancel is not a request: its fingerprint says so.
  lcmt_wbp_cancel cancel{};
  cancel.utime = 0;
  cancel.request_id = "x";
  std::string other(cancel.getEncodedSize(), '\0');
  cancel.encode(other.data(), 0, static_cast<int>(other.size()));
  const std::string error = DecodeMessage(other.data(), other.size(), 0, "req", &out);
  EXPECT_EQ(error.rfind("wrong fingerprint: 0x", 0), 0u) << error;
  EXPECT_NE(error.find("is not that of req"), std::string::npos) << error;
}

// Found by fuzz_lcm_request: lcm-gen's decoder keeps a NUL byte inside a string, which its
// encoder then cannot write back (it stops at the NUL, short of the declared size), so an
// answer echoing the request id would carry stray bytes; and it ignores a string's last byte.
// Both are refused as not written by an LCM encoder.
TEST(DecodeMessage, RefusesStringsNoLcmEncoderWrites) {
  const std::string bytes = Encode(SomeRequest());
  lcmt_wbp_plan_request out{};
  // request_id "id-1" is at bytes 8 + 8 (utime) + 4 (length): make it "id\01".
  std::string with_nul = bytes;
  ASSERT_EQ(with_nul.substr(20, 5), std::string("id-1\0", 5));
  with_nul[22] = '\0';
  EXPECT_NE(DecodeMessage(with_nul.data(), with_nul.size(), 0, "req", &out)
                .find("malformed req: not as an LCM encoder writes it"),
            std::string::npos);
  std::string unterminated = bytes;
  unterminated[24] = 'x';  // the NUL that ends "id-1"
  EXPECT_NE(DecodeMessage(unterminated.data(), unterminated.size(), 0, "req", &out)
                .find("not as an LCM encoder writes it"),
            std::string::npos);
}

// Found by fuzz_lcm_request (UBSan): a string length of INT_MIN made lcm-gen's `len - 1`
// overflow and, wrapped, read 2 GB past the message. cmake/harden_lcm_headers.cmake makes the
// generated decoders refuse lengths below 1; 0 and -5 are refused the same way.
TEST(DecodeMessage, RefusesStringLengthsBelowOne) {
  const std::string bytes = Encode(SomeRequest());
  lcmt_wbp_plan_request out{};
  for (const std::uint32_t length : {0x80000000u, 0u, 0xfffffffbu}) {
    std::string crafted = bytes;
    for (int i = 0; i < 4; ++i) {
      crafted[16 + i] = static_cast<char>((length >> (24 - 8 * i)) & 0xff);  // request_id's
    }
    EXPECT_NE(DecodeMessage(crafted.data(), crafted.size(), 0, "req", &out)
                  .find("truncated or malformed req"),
              std::string::npos)
        << length;
  }
}

TEST(ModelCache, LoadsOncePerContentAndAgainWhenTheFileChanges) {
  const fs::path dir = fs::temp_directory_path() / ("wbp_model_cache_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path urdf = dir / "arm6.urdf";
  fs::copy_file(WBP_SOURCE_DIR "/examples/ik/arm/arm6.urdf", urdf,
                fs::copy_options::overwrite_existing);
  ModelCache cache;
  UrdfLoadOptions options;
  options.floating_base = false;
  const auto a = cache.Load(urdf.string(), options);
  const auto b = cache.Load(urdf.string(), options);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(cache.hits(), 1u);
  EXPECT_EQ(cache.misses(), 1u);
  // Other options: another model.
  options.floating_base = true;
  const auto c = cache.Load(urdf.string(), options);
  EXPECT_NE(c.get(), a.get());
  EXPECT_EQ(c->nq, a->nq + 7);
  // The file changes: loaded again.
  options.floating_base = false;
  std::ofstream(urdf, std::ios::app) << "\n<!-- changed -->\n";
  const auto d = cache.Load(urdf.string(), options);
  EXPECT_NE(d.get(), a.get());
  EXPECT_EQ(cache.misses(), 3u);
  EXPECT_EQ(cache.size(), 3u);
  fs::remove_all(dir);
}

// Receives plans on a bus.
class Received {
 public:
  void On(const lcm::ReceiveBuffer*, const std::string&, const lcmt_wbp_plan* m) {
    plans.push_back(*m);
  }
  std::vector<lcmt_wbp_plan> plans;
};

// PlanPublisher on an in-process bus: the message carries the plan's knots, contacts, names,
// its independent check and the plan file, which reads back to the same plan.
TEST(PlanPublisher, PublishesAPlanWithItsCheck) {
  testing::SyntheticPlan standing = testing::StandingQuadruped();
  standing.plan.solver.solved = true;
  lcm::LCM bus("memq://");
  ASSERT_TRUE(bus.good());
  Received received;
  bus.subscribe("PLANS", &Received::On, &received);
  PlanPublisher publisher(bus, "PLANS");
  const PlanCheckReport check = publisher.Publish(standing.plan, *standing.model);
  EXPECT_TRUE(check.ok());
  bus.handleTimeout(1000);
  ASSERT_EQ(received.plans.size(), 1u);
  const lcmt_wbp_plan& m = received.plans[0];
  EXPECT_TRUE(m.solved);
  ASSERT_EQ(m.num_knots, standing.plan.num_knots());
  ASSERT_EQ(m.num_contacts, 4);
  EXPECT_EQ(m.contact_names[0], standing.plan.contacts[0].name);
  EXPECT_EQ(m.num_q, standing.model->nq);
  EXPECT_EQ(m.num_joints, standing.model->nv - 6);
  const PlanKnot& k = standing.plan.knots[2];
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.knots[2].com[i], k.com[i]);
    EXPECT_EQ(m.knots[2].contacts[1].f_W[i], k.contacts[1].force_W[i]);
    EXPECT_EQ(m.knots[2].linear_momentum[i], standing.model->total_mass * k.com_velocity[i]);
  }
  EXPECT_EQ(m.knots[2].contacts[1].active, k.contacts[1].active);
  EXPECT_EQ(m.knots[2].q[0], k.q[0]);
  EXPECT_EQ(m.num_residuals, static_cast<int>(check.categories.size()));
  for (const lcmt_wbp_residual& r : m.residuals) EXPECT_TRUE(r.ok) << r.name;
  const Plan back = ParsePlanJson(m.plan_json, "message");
  EXPECT_EQ(back.num_knots(), standing.plan.num_knots());
  EXPECT_EQ(PlanToJson(back), PlanToJson(standing.plan));
}

}  // namespace
}  // namespace wbp
