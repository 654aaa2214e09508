// The skin stage of one connection (thesis 4.5), run by the Evaluator after the bone stage:
//   1. skin follow: the moving part's skin follows its bones (reference = the part before the
//      connection, bones matched by id; inserted vertebrae have no reference and are skipped),
//      with the borders it already shares with other connected parts held still;
//   2. extrusion along the inserted vertebrae's path, or shortening when vertebrae were removed;
//   3. seam alignment: its border pairs one to one with the other part's and snaps onto it
//      (borders of different counts first meet through a transition band, transition_band.h);
//   4. smoothing across the seam with volume restore, all other borders locked;
//   5. beyond the thesis, bones stay under the skin (engine/skin/enclose_bones.h): the mover's
//      skin is moved out of other parts' skins it dips into, and where a bone of either part lies
//      under no skin the nearest skin of the two is pushed back out past it. Only the two parts
//      of the connection change.
// The moving part is the out part, except for head -> neck (type 4), where the skull stays and
// the neck moved: the neck's skin then moves to the head's.
// Statistics go to ConnectionStats::skin. Never throws; a stage that cannot run is reported in
// skin.problems and leaves the skin as the previous stage left it.
#pragma once

#include "engine/creature/creature_state.h"
#include "engine/skin/enclose_bones.h"  // boneVerticesOutsideSkin(s), the measure
#include "engine/skin/smooth.h"

namespace bm {

struct SkinStageOptions {
  SmoothOptions smooth = [] {
    SmoothOptions s;
    s.outFalloff = true;
    // One Jacobi step of the two-ring average already blends a seam on these low-resolution
    // skins; more steps shrink thin limbs faster than volume restore brings them back (measured
    // on the dog: lower leg + thigh lose 10% with one step, 30% with two or more).
    s.iterations = 1;
    s.maxStepFraction = 0.35f;
    return s;
  }();
  bool measureBonesOutside = true;  // count the mover's bone vertices under no part's skin (Embree rays)
  bool encloseBones = true;         // push the skin back out where smoothing let a bone through
};

void runSkinStage(CreatureState& state, const PartConnection& c, const PartState& outBefore,
                  const PartState& inBefore, ConnectionStats& stats, const SkinStageOptions& options);

// The Evaluator's SkinStage with default options (every quality figure measured: for the
// command line and its report).
void skinStage(CreatureState& state, const PartConnection& c, const PartState& outBefore,
               const PartState& inBefore, ConnectionStats& stats);

// The same for live editing: no bones-outside count, no volume measurement, one volume-restore
// pass. The skin differs from skinStage's only by the second restore pass.
void skinStageInteractive(CreatureState& state, const PartConnection& c, const PartState& outBefore,
                          const PartState& inBefore, ConnectionStats& stats);

}  // namespace bm
