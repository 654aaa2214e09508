#!/usr/bin/env bash
# Makes the classic-chimera examples in assets/examples from their recipes, with `beastmaster new`:
# New from animal, then parts chosen per slot as the editor's part selectors choose them (sized to
# their sockets, keeping their posture, the creature stood on the ground). Run
# scripts/make_gallery.sh afterwards for their pictures. Needs the release build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/app/beastmaster
example() {  # NAME ANIMAL [--set PART=ANIMAL]...
  local name=$1
  shift
  "$bin" new "$@" --library assets/animals --out "assets/examples/$name.beast.json" --force
}
# A wolf's head and neck on a man, on a bear's thighs and a dog's hocks and paws, with a bear's clawed
# hands; the neck raised in pose mode so it stands up from the man's shoulders (kept at a dog's 42
# degrees, or a wolf's head on the man's own upright neck, the head sat on his chest).
example werewolf human --set Head=dog --set Neck=dog --set Thigh=bear --set LowerLeg=dog --set Pes=dog --set Tail=dog \
  --set Manus=bear --pose Neck_Cervical07=15,0,0 --pose Neck_Cervical06=15,0,0 --pose Neck_Cervical05=15,0,0
# A horse with a golden eagle's wings on its back, its forelegs kept, the wings raised in pose mode
# (spread level they are edge-on sticks from the side and a board from above).
example pegasus horse --set Wings=eagle --pose LtUpperArm2_Humerus=45,0,20 --pose RtUpperArm2_Humerus=45,0,-20
# A lion with a golden eagle's head and neck (smaller than the maned neck makes them), and the eagle's
# wings on its back, its forelegs kept, the wings raised as the pegasus's.
example griffin lion --set Head=eagle --set Neck=eagle --scale Neck=0.6 --set Wings=eagle \
  --pose LtUpperArm2_Humerus=45,0,20 --pose RtUpperArm2_Humerus=45,0,-20
# A lion with a man's head (the man's neck sized to a maned lion's is twice too wide: halved).
example sphinx lion --set Head=human --set Neck=human --scale Neck=0.5
# A man with a bull's head and neck, made larger than a man's neck makes them.
example minotaur human --set Head=bull --set Neck=bull --scale Neck=1.7
# A Nile crocodile with a fruit bat's membrane wings on its back, made a dragon's size (about 2.6 times
# the bat's) and raised and swept back in pose mode, so they read from the side rather than edge-on.
example dragon crocodile --set Wings=bat --scale Wings=2.28 \
  --pose LtUpperArm2_Humerus=40,0,20 --pose LtForearm2_Radius=15,0,0 --pose LtManus2=-10,0,0 \
  --pose RtUpperArm2_Humerus=40,0,-20 --pose RtForearm2_Radius=15,0,0 --pose RtManus2=-10,0,0
# A horse with a man's torso, arms, neck and head standing on its chest's front in place of its neck.
example centaur horse --set Torso=human
