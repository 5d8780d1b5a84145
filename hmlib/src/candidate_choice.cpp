/// @file candidate_choice.cpp - hmLib module: which of the candidates a localisation accepted wins.
#include "candidate_choice.h"

#include "world_distance.h"

#include <algorithm>
#include <cstddef>

namespace hlmodule {

namespace {

bool overlap(const tlWindow &a, const tlWindow &b)
{
    return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

} // namespace

int chooseCandidate(const std::vector<AcceptedCandidate> &accepted, const tlPoint *reference,
                    const tlPoint *shoulder, double armEndMaxApartCm)
{
    auto oneArm = [armEndMaxApartCm](const AcceptedCandidate &a, const AcceptedCandidate &b) {
        return overlap(a.extent, b.extent) &&
               (armEndMaxApartCm <= 0.0 || distanceCm(a.found, b.found) <= armEndMaxApartCm);
    };
    int best = -1;
    double bestDistance = 0.0;
    for (std::size_t i = 0; i < accepted.size(); ++i) {
        const AcceptedCandidate &c = accepted[i];
        if (shoulder && std::any_of(accepted.begin(), accepted.end(), [&](const AcceptedCandidate &o) {
                return &o != &c && oneArm(o, c) &&
                       distanceCm(o.found, *shoulder) > distanceCm(c.found, *shoulder);
            }))
            continue;
        // Smaller is better: the distance to the reference, or minus the disparity.
        const double distance = reference ? distanceCm(c.found, *reference) : -c.found.id;
        if (best < 0 || distance < bestDistance) {
            best = static_cast<int>(i);
            bestDistance = distance;
        }
    }
    return best;
}

} // namespace hlmodule
