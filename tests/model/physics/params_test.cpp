// Parameter table: defaults match spec section 7, ranges refuse bad values with messages that
// name the key, the value and the allowed range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "model/physics/params.h"

using namespace heavelab;

namespace {
std::string errorOf(auto&& fn) {
    try {
        fn();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(ParamTable, KeysAreUniqueAndInEnumOrder) {
    std::set<std::string> keys;
    int i = 0;
    for (const auto& s : paramTable()) {
        EXPECT_EQ(static_cast<int>(s.id), i++);
        EXPECT_TRUE(keys.insert(std::string(s.key)).second) << s.key;
        EXPECT_FALSE(s.unit.empty()) << s.key;
        EXPECT_LE(s.min, s.max) << s.key;
        if (!s.derivable) {
            EXPECT_GE(s.def, s.min) << s.key;
            EXPECT_LE(s.def, s.max) << s.key;
        }
    }
    EXPECT_EQ(keys.size(), kParamCount);
}

TEST(ParamTable, DefaultsAreThePaperParameters) {
    const Params p;
    EXPECT_DOUBLE_EQ(p[P::D_sea], 1200);
    EXPECT_DOUBLE_EQ(p[P::D_drill], 1500);
    EXPECT_DOUBLE_EQ(p[P::B], 0.777);
    EXPECT_DOUBLE_EQ(p[P::EA_string], 2.73e9);
    EXPECT_DOUBLE_EQ(p[P::kh], 1.5e7);
    EXPECT_DOUBLE_EQ(p[P::ks2], -0.9987735797);
    EXPECT_DOUBLE_EQ(p[P::ks3], 0.0606288004);
    EXPECT_DOUBLE_EQ(p[P::tau_d], 0.07);
    EXPECT_DOUBLE_EQ(p[P::k6], 1.2e6);
    EXPECT_DOUBLE_EQ(p[P::c6], 1.0e5);
    EXPECT_DOUBLE_EQ(p[P::W_bit], 60000);
    EXPECT_DOUBLE_EQ(p[P::v_eps], 1e-3);
    EXPECT_DOUBLE_EQ(p[P::rtol], 1e-8);
    EXPECT_DOUBLE_EQ(p[P::atol], 1e-9);
    EXPECT_DOUBLE_EQ(p[P::max_step], 0.05);
    EXPECT_DOUBLE_EQ(p[P::dt_out], 0.005);
    EXPECT_FALSE(p.isSet(P::k3));
    EXPECT_FALSE(p.isSet(P::p0));
    EXPECT_EQ(p.heaveType(), HeaveType::kRegular);
    EXPECT_NO_THROW(p.validate());
}

TEST(ParamTable, OutOfRangeNamesKeyValueAndRange) {
    Params p;
    const std::string msg = errorOf([&] { p.set(P::D_sea, 4000); });
    EXPECT_NE(msg.find("D_sea"), std::string::npos) << msg;
    EXPECT_NE(msg.find("4000"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[50, 3000]"), std::string::npos) << msg;
    EXPECT_NE(msg.find(" m"), std::string::npos) << msg;
    EXPECT_DOUBLE_EQ(p[P::D_sea], 1200) << "a refused value must not be stored";
}

TEST(ParamTable, NanAndInfinityAreRefused) {
    Params p;
    EXPECT_NE(errorOf([&] { p.set(P::k6, std::numeric_limits<double>::quiet_NaN()); }).find("k6"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { p.set(P::k6, std::numeric_limits<double>::infinity()); }).find("finite"),
              std::string::npos);
}

TEST(ParamTable, TextValuesAreTyped) {
    Params p;
    p.setFromString("sub_on", "true");
    EXPECT_TRUE(p.flag(P::sub_on));
    p.setFromString("heave_type", "jonswap");
    EXPECT_EQ(p.heaveType(), HeaveType::kJonswap);
    p.setFromString("k3", "2.5e6");
    EXPECT_TRUE(p.isSet(P::k3));
    p.setFromString("k3", "null");
    EXPECT_FALSE(p.isSet(P::k3));
    EXPECT_NE(errorOf([&] { p.setFromString("k6", "hard"); }).find("not a number"), std::string::npos);
    EXPECT_NE(errorOf([&] { p.setFromString("k6", "1e6x"); }).find("k6"), std::string::npos);
    EXPECT_NE(errorOf([&] { p.setFromString("nonsense", "1"); }).find("unknown parameter 'nonsense'"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { p.setFromString("heave_type", "storm"); }).find("regular"), std::string::npos);
    EXPECT_NE(errorOf([&] { p.setFromString("n_comp", "2.5"); }).find("whole number"), std::string::npos);
    EXPECT_NE(errorOf([&] { p.setFromString("D_sea", "null"); }).find("not a derived"), std::string::npos);
}

TEST(ParamTable, DelayBelowTenMillisecondsIsRefused) {
    Params p;
    p.set(P::tau_d, 0.005);
    const std::string msg = errorOf([&] { p.validate(); });
    EXPECT_NE(msg.find("tau_d"), std::string::npos);
    EXPECT_NE(msg.find("0.01"), std::string::npos);
    p.set(P::tau_d, 0.0);
    EXPECT_NO_THROW(p.validate());
}
