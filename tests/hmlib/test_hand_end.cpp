// test_hand_end.cpp - which end of an arm's skin is the hand (hlmodule::handEndOf), on scripted blobs in a small mask.
#include "hand_end.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace {

constexpr int kWidth = 64, kHeight = 40;
constexpr double kPixelCm = 0.6; // a pixel's side at 180 cm with f = 300 px

// A small skin mask: a hand (an ellipse) alone or at the end of a forearm
// (a band of rows), as the module's flood fill would leave it.
struct Mask {
    std::vector<unsigned char> skin = std::vector<unsigned char>(kWidth * kHeight, 0);
    void ellipse(double cu, double cv, double ru, double rv)
    {
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x)
                if ((x - cu) * (x - cu) / (ru * ru) + (y - cv) * (y - cv) / (rv * rv) <= 1.0)
                    skin[y * kWidth + x] = 1;
    }
    void rect(int x0, int y0, int x1, int y1)
    {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                skin[y * kWidth + x] = 1;
    }
    // Every skin pixel with its distance from a shoulder to the left of the
    // mask: `cmPerPx` [cm] more for every pixel to the right (an arm seen
    // side on gains kPixelCm a pixel; bent towards the camera, much less).
    hlmodule::ArmSkin arm(double cmPerPx) const
    {
        return skinAt([cmPerPx](int x, int) { return 20.0 + cmPerPx * x; });
    }
    // Every skin pixel with its distance from a shoulder beside the
    // mask's middle row (the elbow at the bottom row and the hand at the
    // top equally far, 36 cm, the forearm between nearer, 28 cm at row 20:
    // a forearm raised from its elbow, seen from the front), the shoulder
    // at row `shoulderV`, a raised end allowed in every column.
    hlmodule::ArmSkin raisedArm(double shoulderV) const
    {
        hlmodule::ArmSkin out = skinAt([](int, int y) { return 28.0 + 0.4 * std::abs(y - 20); });
        out.raisedBelowV = shoulderV;
        out.raisedMinU = 0.0;
        out.raisedMaxU = kWidth;
        return out;
    }
    // Every skin pixel with its distance from the shoulder,
    // `shoulderCmAt(x, y)` [cm].
    template <typename ShoulderCmAt> hlmodule::ArmSkin skinAt(ShoulderCmAt shoulderCmAt) const
    {
        hlmodule::ArmSkin out;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x)
                if (skin[y * kWidth + x]) {
                    out.u.push_back(static_cast<float>(x));
                    out.v.push_back(static_cast<float>(y));
                    out.shoulderCm.push_back(shoulderCmAt(x, y));
                }
        return out;
    }
};

// The hand: 16 x 14 px (9.6 x 8.4 cm, 63 cm2) centred at (46, 20).
constexpr double kHandU = 46.0, kHandV = 20.0;

Mask handAlone()
{
    Mask mask;
    mask.ellipse(kHandU, kHandV, 8.0, 7.0);
    return mask;
}

// The hand at the right end of a 24 x 12 px forearm (14.4 x 7.2 cm): 167 cm2 of skin.
Mask handWithForearm()
{
    Mask mask = handAlone();
    mask.rect(14, 14, 38, 26);
    return mask;
}

// The hand with 12 px (7.2 cm) of a forearm bent towards the camera beyond
// it, 14 px (8.4 cm) wide with the elbow's round: 123 cm2 of skin.
Mask handWithShortForearm()
{
    Mask mask = handAlone();
    mask.rect(26, 13, 38, 27);
    return mask;
}

// The hand (12 x 10 px, 7.2 x 6 cm) at the right end of a forearm 8 px
// (4.8 cm) wide lying across the body beyond it: 22 px (13.2 cm) of skin
// in the image, 66 cm2, as the still scene's resting right arm.
Mask handWithForearmAcross()
{
    Mask mask;
    mask.ellipse(kHandU, kHandV, 6.0, 5.0);
    mask.rect(30, 16, 44, 24);
    return mask;
}

double meanU(const hlmodule::ArmSkin &arm)
{
    double sum = 0.0;
    for (float u : arm.u)
        sum += u;
    return sum / static_cast<double>(arm.u.size());
}

// The end found on the hand's far half (u within 6 px beyond the hand's
// centre, on its row), not on the forearm.
void expectEndInTheHandsFarHalf(const hlmodule::ArmSkin &arm, const hlModuleParams &params)
{
    std::vector<double> order;
    double u = 0.0, v = 0.0;
    ASSERT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Found);
    EXPECT_GE(u, kHandU);
    EXPECT_LE(u, kHandU + 6.0);
    EXPECT_NEAR(v, kHandV, 1.0);
}

} // namespace

// A hand alone is neither long nor large: it is left where it was found,
// side on or foreshortened.
TEST(HandEnd, HandAloneStays)
{
    const hlModuleParams params;
    std::vector<double> order;
    double u = -1.0, v = -1.0;
    EXPECT_EQ(hlmodule::handEndOf(handAlone().arm(kPixelCm), kPixelCm, params, order, u, v), hlmodule::HandEnd::Alone);
    EXPECT_EQ(hlmodule::handEndOf(handAlone().arm(0.55), kPixelCm, params, order, u, v), hlmodule::HandEnd::Alone);
    EXPECT_EQ(u, -1.0);
}

// Side on, the arm reaches 24 cm from the shoulder (>= forearmMinExtentCm):
// the hand is its last handEndBandCm, whose mean lies on the hand (within
// 3 px = 1.8 cm of its centre), not at the skin's centroid 12 px away.
TEST(HandEnd, LongArmEndsInTheHand)
{
    const hlModuleParams params;
    const hlmodule::ArmSkin arm = handWithForearm().arm(kPixelCm);
    std::vector<double> order;
    double u = 0.0, v = 0.0;
    ASSERT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Found);
    EXPECT_NEAR(u, kHandU, 3.0);
    EXPECT_NEAR(v, kHandV, 1.0);
    EXPECT_GT(u - meanU(arm), 8.0);
}

// Bent towards the camera the arm shows only a few cm of forearm beyond
// the hand: 0.55 cm a pixel from the shoulder over 28 px is 15 cm (2nd to
// 98th percentile), under forearmMinExtentCm, as the rendered resting left
// arm (12-13 cm). Its skin covers 123 cm2, more than forearmMinAreaCm2 (a
// hand alone: 63): the hand is its last handEndShortBandCm (3 cm, 5 px),
// whose mean lies in the hand's far half (the module then measures the
// hand's depth there and moves the point behind the surface), not on the
// forearm (x < 38). Without the area rule the point stays where it was.
TEST(HandEnd, ForeshortenedArmEndsInTheHand)
{
    hlModuleParams params;
    const hlmodule::ArmSkin arm = handWithShortForearm().arm(0.55);
    std::vector<double> order;
    double u = 0.0, v = 0.0;
    expectEndInTheHandsFarHalf(arm, params);
    params.forearmMinAreaCm2 = 0.0;
    params.forearmMinSpanCm = 0.0;
    EXPECT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Alone);
}

// A forearm across the body from a bent elbow: 0.5 cm a pixel from the
// shoulder over 22 px is 11 cm, under forearmMinExtentCm, and its skin
// covers 66 cm2, under forearmMinAreaCm2, but it is 13 cm long in the
// image (forearmMinSpanCm 11; a hand alone, 9.6 cm here, stays above): the
// hand is its last handEndShortBandCm, whose mean lies in the hand's far
// half, not on the forearm. Without the span rule, with more skin needed
// than it covers (forearmSpanMinAreaCm2), or with skin above the
// shoulder's row (a raised or pointing hand), the point stays.
TEST(HandEnd, ForearmAcrossTheBodyEndsInTheHand)
{
    hlModuleParams params;
    hlmodule::ArmSkin arm = handWithForearmAcross().arm(0.5);
    arm.raisedBelowV = 10.0; // the shoulder's row, above the skin
    std::vector<double> order;
    double u = 0.0, v = 0.0;
    expectEndInTheHandsFarHalf(arm, params);
    params.forearmSpanMinAreaCm2 = 70.0;
    u = -1.0;
    EXPECT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Alone);
    params = hlModuleParams{};
    arm.raisedBelowV = 20.0; // a hand raised to the shoulder's row
    EXPECT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Alone);
    arm.raisedBelowV = 10.0;
    params.forearmMinSpanCm = 0.0;
    EXPECT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Alone);
    EXPECT_EQ(u, -1.0);
}

// A far end wider on average than handEndMaxWidthCm (skin-coloured
// furniture joined to the arm: here 40 rows, 24 cm, tall) is no hand.
TEST(HandEnd, WideEndIsNoHand)
{
    const hlModuleParams params;
    std::vector<double> order;
    double u = 0.0, v = 0.0;
    Mask mask = handWithForearm();
    mask.rect(38, 0, 64, 40);
    EXPECT_EQ(hlmodule::handEndOf(mask.arm(kPixelCm), kPixelCm, params, order, u, v), hlmodule::HandEnd::Wide);
    Mask shortArm = handWithShortForearm();
    shortArm.rect(38, 0, 64, 40);
    EXPECT_EQ(hlmodule::handEndOf(shortArm.arm(0.55), kPixelCm, params, order, u, v), hlmodule::HandEnd::Wide);
}

// A palm raised before the face, seen flat, its forearm side on (crossing
// bareForearms: the end's band measured 103 cm2, 12.9 cm over the 8 cm
// band), here 10.8 cm tall with 97 cm2 in its band: wider than
// handEndMaxWidthCm allows a hand's end, within the bound the module uses
// for an arm that reached the face (handEndBeforeFaceMaxWidthCm).
TEST(HandEnd, RaisedPalmNeedsTheBeforeFaceBound)
{
    hlModuleParams params;
    std::vector<double> order;
    double u = 0.0, v = 0.0;
    Mask raised;
    raised.rect(0, 10, 64, 28); // 38 x 10.8 cm of forearm and palm
    const hlmodule::ArmSkin arm = raised.arm(kPixelCm);
    EXPECT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Wide);
    params.handEndMaxWidthCm = params.handEndBeforeFaceMaxWidthCm;
    ASSERT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Found);
    EXPECT_NEAR(u, 56.0, 1.5); // the band's columns 49-63
    EXPECT_NEAR(v, 18.5, 0.5);
}

// A forearm raised from its elbow before the face (crossing hard): the
// elbow and the hand are both 36 cm from the shoulder, so the end band
// (the last 8 cm; the arm spans only 8 cm, so the short band's 3 cm
// first) holds all of the forearm's 24 cm, wider than a hand; the hand was
// measured down the forearm, 15-25 cm off. The band spans 23 cm in height
// (>= handEndRaisedMinSpanCm) and its top is above the shoulder's row: its
// top handEndRaisedBandCm is the hand, within 1.5 px of its centre. Off
// (handEndRaisedBandCm 0), the end is Wide; with the top below the
// shoulder (a hand resting), off to the side of the blob (a cabinet joined
// to the arm) or on the other hand (the crossed arms' skin joined), too.
TEST(HandEnd, RaisedForearmEndsInItsTopHand)
{
    hlModuleParams params;
    std::vector<double> order;
    double u = 0.0, v = 0.0;
    Mask raised;
    raised.rect(26, 0, 38, kHeight);     // the forearm, 12 px (7.2 cm) wide
    raised.ellipse(32.0, 6.0, 8.0, 6.0); // the hand at its top
    hlmodule::ArmSkin arm = raised.raisedArm(20.0);
    ASSERT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Found);
    EXPECT_NEAR(u, 32.0, 1.0);
    EXPECT_NEAR(v, 6.0, 1.5);
    params.handEndRaisedBandCm = 0.0;
    EXPECT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Wide);
    params = hlModuleParams{};
    EXPECT_EQ(hlmodule::handEndOf(raised.raisedArm(0.0), kPixelCm, params, order, u, v), hlmodule::HandEnd::Wide);
    hlmodule::ArmSkin aside = arm;
    aside.raisedMinU = 40.0;
    EXPECT_EQ(hlmodule::handEndOf(aside, kPixelCm, params, order, u, v), hlmodule::HandEnd::Wide);
    arm.otherHandU = 33.0;
    arm.otherHandV = 5.0;
    arm.otherHandPx = 10.0;
    EXPECT_EQ(hlmodule::handEndOf(arm, kPixelCm, params, order, u, v), hlmodule::HandEnd::Wide);
}

// The hand's own pixels (handPixelsOf) of the side-on arm: those within
// 7 cm (11.7 px) of its farthest pixel (the 98th percentile; up to 2 cm
// beyond it), all on the hand (x >= 38: none of the forearm's rect, whose
// skin is more than the hand's) and reaching the hand's tip (x 54); with
// the band as wide as the arm (40 cm) every pixel; with it 0, none.
TEST(HandEnd, HandPixelsAreTheArmsLastCentimetres)
{
    const hlmodule::ArmSkin arm = handWithForearm().arm(kPixelCm);
    std::vector<double> order;
    std::vector<float> u, v;
    hlmodule::handPixelsOf(arm, 7.0, order, u, v);
    ASSERT_GE(u.size(), 60u);
    ASSERT_EQ(u.size(), v.size());
    EXPECT_GE(*std::min_element(u.begin(), u.end()), 38.0f);
    EXPECT_EQ(*std::max_element(u.begin(), u.end()), 54.0f);
    EXPECT_LT(u.size(), arm.u.size() / 2);
    hlmodule::handPixelsOf(arm, 40.0, order, u, v);
    EXPECT_EQ(u.size(), arm.u.size());
    hlmodule::handPixelsOf(arm, 0.0, order, u, v);
    EXPECT_TRUE(u.empty() && v.empty());
}

// Where the arm leads from its hand (armLeadOf): the forearm's far end, 24
// px (14.4 cm) of forearm and the hand's far half beyond the hand's end,
// across the image (towards -X, the image's left) and level; a hand alone
// leads no farther than its own half length (under handArmLeadCm), and
// under 6 pixels nothing is measured.
TEST(HandEnd, ForearmLeadsBackFromItsHand)
{
    std::vector<double> order;
    const hlmodule::ArmSkin arm = handWithForearm().arm(kPixelCm);
    const std::optional<hlmodule::ArmLead> lead = hlmodule::armLeadOf(arm, kHandU + 6.0, kHandV, kPixelCm, order);
    ASSERT_TRUE(lead.has_value());
    EXPECT_NEAR(lead->dxCm, -(kHandU + 6.0 - 14.0) * kPixelCm, 1.5);
    EXPECT_NEAR(lead->dyCm, 0.0, 1.0);
    EXPECT_NEAR(lead->spanCm, (kHandU + 8.0 - 14.0) * kPixelCm, 1.5);
    const std::optional<hlmodule::ArmLead> alone =
        hlmodule::armLeadOf(handAlone().arm(kPixelCm), kHandU, kHandV, kPixelCm, order);
    ASSERT_TRUE(alone.has_value());
    EXPECT_LT(std::abs(alone->dxCm), hlModuleParams{}.handArmLeadCm);
    hlmodule::ArmSkin few;
    few.u = {1, 2, 3, 4, 5};
    few.v = {1, 1, 1, 1, 1};
    EXPECT_FALSE(hlmodule::armLeadOf(few, 1.0, 1.0, kPixelCm, order).has_value());
}
