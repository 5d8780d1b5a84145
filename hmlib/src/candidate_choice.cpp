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
                    const tlPoint *shoulder)
{
    int best = -1;
    double bestDistance = 0.0;
    for (std::size_t i = 0; i < accepted.size(); ++i) {
        const AcceptedCandidate &c = accepted[i];
        if (shoulder && std::any_of(accepted.begin(), accepted.end(), [&](const AcceptedCandidate &o) {
                return &o != &c && overlap(o.extent, c.extent) &&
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
