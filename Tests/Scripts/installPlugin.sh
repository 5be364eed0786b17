#!/usr/bin/env bash
# Make/install-plugin on small fake B-Human 2021-style trees (the real ones are not available in
# CI): files copied, providers and deck entry in, a second run changes nothing, --uninstall
# restores the originals byte for byte, changed files and non-trees are refused.
# Usage: installPlugin.sh SOURCE_DIR WORK_DIR
set -euo pipefail

SRC="$1"
WORK="$2"
INSTALL="$SRC/Make/install-plugin"
fail() { echo "FAILED: $*" >&2; exit 1; }
step() { echo "--- $*"; }

rm -rf "$WORK"
mkdir -p "$WORK"

# A tree with B-Human 2021's layout and file formats, cut down; DECK is the gameplay deck.
make_tree() # DIR DECK-TEXT
{
  local t="$1"
  mkdir -p "$t/Src/Tools/Module" "$t/Src/Tools/BehaviorControl/Framework/Card" \
           "$t/Src/Representations/BehaviorControl" "$t/Src/Modules/BehaviorControl" \
           "$t/Config/Scenarios/Default/BehaviorControl" "$t/Config/Scenarios/2D" "$t/Config/Scenarios/Replay"
  echo '#pragma once' >"$t/Src/Tools/Module/Module.h"
  echo '#pragma once' >"$t/Src/Tools/BehaviorControl/Framework/Card/Card.h"
  cat >"$t/Src/Representations/BehaviorControl/BehaviorStatus.h" <<'EOF'
#pragma once
STREAMABLE(BehaviorStatus,
{
  ENUM(Activity,
  {,
    unknown,

    codeReleaseKickAtGoal,
    codeReleasePositionForKickOff,
  }),
  (Activity)(unknown) activity,
});
EOF
  cat >"$t/Config/Scenarios/Default/threads.cfg" <<'EOF'
defaultRepresentations = [
  GoalPostsPercept,
];
threads = [
  {
    name = Upper;
    priority = 0;
    executionUnit = Perception;
    representationProviders = [
      {representation = BallPercept; provider = BallPerceptor;},
      {representation = FrameInfo; provider = CameraProvider;},
    ];
  }, {
    name = Cognition;
    priority = 1;
    debugReceiverSize = 2000000;
    executionUnit = Cognition;
    representationProviders = [
      {representation = BallPercept; provider = PerceptionBallPerceptProvider;},
      {representation = FrameInfo; provider = PerceptionFrameInfoProvider;},

      {representation = ActivationGraph; provider = BehaviorControl;},
      {representation = BallModel; provider = BallStateEstimator;},
      {representation = BehaviorStatus; provider = BehaviorControl;},
      {representation = DamageConfigurationHead; provider = ConfigurationDataProvider;},
      {representation = EnhancedKeyStates; provider = KeyStateEnhancer;},
      {representation = FieldBall; provider = FieldBallProvider;},
      {representation = RobotPose; provider = SelfLocator;},
    ];
  },{
    name = Motion;
    priority = 20;
    executionUnit = Motion;
    representationProviders = [
      {representation = OdometryData; provider = InertialDataProvider;},
    ];
  },
];
EOF
  # A scenario whose Cognition thread runs the behaviour (gets the providers too) ...
  cat >"$t/Config/Scenarios/2D/threads.cfg" <<'EOF'
threads = [
  {
    name = Cognition;
    executionUnit = Cognition2D;
    representationProviders = [
      {representation = BehaviorStatus; provider = BehaviorControl;},
      {representation = GameInfo; provider = GameDataProvider;},
    ];
  },
];
EOF
  # ... and one that does not (left alone).
  cat >"$t/Config/Scenarios/Replay/threads.cfg" <<'EOF'
threads = [
  {
    name = Cognition;
    executionUnit = Cognition;
    representationProviders = [
      {representation = RobotPose; provider = LogDataProvider;},
    ];
  },
];
EOF
  printf '%s' "$2" >"$t/Config/Scenarios/Default/BehaviorControl/gameplayCard.cfg"
  printf 'rootCard = "GameControlCard";\n' >"$t/Config/Scenarios/Default/behaviorControl.cfg"
  chmod 640 "$t/Config/Scenarios/Default/threads.cfg"
}

DECK_2021='ownFreeKick = {
  sticky = false;
  cards = [
    CodeReleaseKickAtGoalCard
  ];
};
normalPlay = {
  sticky = false;
  cards = [
    CodeReleaseKickAtGoalCard
  ];
};
'
DECK_ROLES='normalPlay = {
  sticky = false;
  cards = [
    CodeReleaseKickAtGoalCard
  ];
};

defenderone = {
  sticky = false;
  cards = [
    OpponentKickoffCard,
    Interceptor1Card,
    DefenderoneCard
  ];
};
striker = {
  sticky = false;
  cards = [
    BasicStrikerCard,
  ];
};
'

# Compares two trees, file contents, modes and all.
same_tree() # A B
{
  diff -r "$1" "$2" >/dev/null || return 1
  [[ "$(cd "$1" && find . -printf '%p %m %y\n' | LC_ALL=C sort)" == "$(cd "$2" && find . -printf '%p %m %y\n' | LC_ALL=C sort)" ]]
}

plugin_files()
{
  sed -e 's/#.*//' -e 's/[[:space:]]//g' "$SRC/Make/pluginFiles.txt" | grep -v '^$'
}

T="$WORK/tree"
make_tree "$T" "$DECK_2021"
cp -a "$T" "$WORK/tree.orig"

step "a directory that is not a B-Human tree is refused"
mkdir -p "$WORK/notATree/Src"
rc=0; out="$("$INSTALL" "$WORK/notATree" 2>&1)" || rc=$?
[[ $rc -ne 0 && "$out" == *"not a B-Human 2021-style tree"* ]] || fail "non-tree: rc $rc, output: $out"
[[ -z "$(ls -A "$WORK/notATree/Src")" && ! -e "$WORK/notATree/.mcsda-install" ]] || fail "non-tree was changed"
rc=0; "$INSTALL" "$WORK/noSuchDir" >/dev/null 2>&1 || rc=$?
[[ $rc -ne 0 ]] || fail "a missing directory was accepted"
rc=0; "$INSTALL" --bogus "$T" >/dev/null 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "an unknown option gave exit status $rc, not 2"
rc=0; "$INSTALL" --uninstall "$T" >/dev/null 2>&1 || rc=$?
[[ $rc -ne 0 ]] || fail "--uninstall of a tree without installation succeeded"
"$INSTALL" --help | grep -q -- '--uninstall' || fail "--help does not describe --uninstall"

step "install"
"$INSTALL" "$T"
while IFS= read -r p; do
  [[ -f "$T/$p" ]] || fail "$p not installed"
  [[ "$p" == Config/Scenarios/Default/BehaviorControl/mcsdaDefenderCard.cfg ]] && continue
  cmp -s "$SRC/$p" "$T/$p" || fail "$p differs from the plugin's file"
done < <(plugin_files)
# The tree has no mcsdaDefender activity: the card reports unknown there.
grep -q '^activity = unknown;' "$T/Config/Scenarios/Default/BehaviorControl/mcsdaDefenderCard.cfg" \
  || fail "the card's activity was not adapted to the tree"
expected="$(sed -n '/name = Cognition/,/^    \];/p' "$WORK/tree.orig/Config/Scenarios/Default/threads.cfg" \
  | sed '/DamageConfigurationHead/a\
      {representation = DefenderAction; provider = DefenderActionProvider;},\
      {representation = DefenderDemonstrations; provider = OpponentDefenderObserver;},\
      {representation = DefenderPolicy; provider = DefenderPolicyProvider;},\
      {representation = DefenderRole; provider = DefenderPolicyProvider;},')"
[[ "$(sed -n '/name = Cognition/,/^    \];/p' "$T/Config/Scenarios/Default/threads.cfg")" == "$expected" ]] \
  || fail "Default/threads.cfg: providers not in sorted place in the Cognition thread"
[[ $(grep -c 'provider = Defender\|provider = OpponentDefenderObserver' "$T/Config/Scenarios/Default/threads.cfg") -eq 4 ]] \
  || fail "Default/threads.cfg: providers added more than once or outside Cognition"
[[ $(grep -c 'Defender' "$T/Config/Scenarios/2D/threads.cfg") -eq 4 ]] || fail "2D/threads.cfg: providers missing"
cmp -s "$WORK/tree.orig/Config/Scenarios/Replay/threads.cfg" "$T/Config/Scenarios/Replay/threads.cfg" \
  || fail "Replay/threads.cfg (no BehaviorControl) was changed"
# No defender card anywhere: MCSDADefenderCard goes before the catch-all card of normalPlay.
expected_deck="$(printf '%s' "$DECK_2021" | awk '/^normalPlay/ { np = 1 } np && /CodeReleaseKickAtGoalCard/ { print "    MCSDADefenderCard,"; np = 0 } { print }')"
[[ "$(cat "$T/Config/Scenarios/Default/BehaviorControl/gameplayCard.cfg")" == "$expected_deck" ]] \
  || fail "gameplayCard.cfg: MCSDADefenderCard not (only) before the catch-all card of normalPlay"
[[ -f "$T/.mcsda-install/manifest" ]] || fail "no manifest"

step "a second run changes nothing"
cp -a "$T" "$WORK/tree.once"
out="$("$INSTALL" "$T")"
[[ "$out" == *"nothing to do"* ]] || fail "second run: $out"
same_tree "$WORK/tree.once" "$T" || fail "the second run changed the tree"

step "a file changed by the team is not overwritten"
f="$T/Src/Modules/BehaviorControl/DefenderPolicyProvider/DefenderPolicyProvider.cpp"
echo "// team change" >>"$f"
cp -a "$T" "$WORK/tree.changed"
rc=0; out="$("$INSTALL" "$T" 2>&1)" || rc=$?
[[ $rc -ne 0 && "$out" == *"DefenderPolicyProvider.cpp (changed in the tree"* ]] || fail "changed file: rc $rc, output: $out"
rc=0; out="$("$INSTALL" --uninstall "$T" 2>&1)" || rc=$?
[[ $rc -ne 0 && "$out" == *"DefenderPolicyProvider.cpp"* ]] || fail "uninstall over a changed file: rc $rc, output: $out"
same_tree "$WORK/tree.changed" "$T" || fail "a refused run changed the tree"
cp "$SRC/Src/Modules/BehaviorControl/DefenderPolicyProvider/DefenderPolicyProvider.cpp" "$f"

step "--policy installs another policy file, updating the installed one"
printf '// a newly trained policy\nname = "test";\niteration = 3;\ntrees = [];\n' >"$WORK/newPolicy.cfg"
"$INSTALL" --policy "$WORK/newPolicy.cfg" "$T" >/dev/null
cmp -s "$WORK/newPolicy.cfg" "$T/Config/Policies/mcsdaDefender.cfg" || fail "--policy: policy not installed"
out="$("$INSTALL" --policy "$WORK/newPolicy.cfg" "$T")"
[[ "$out" == *"nothing to do"* ]] || fail "--policy twice: $out"

step "--uninstall restores the tree byte for byte"
"$INSTALL" --uninstall "$T"
same_tree "$WORK/tree.orig" "$T" || { diff -r "$WORK/tree.orig" "$T" || true; fail "uninstall did not restore the original tree"; }

step "a file the tree already has, different, is refused (nothing changed) unless --force"
mkdir -p "$T/Config/Policies"
echo "// the team's own policy" >"$T/Config/Policies/mcsdaDefender.cfg"
cp -a "$T" "$WORK/tree.own"
rc=0; out="$("$INSTALL" "$T" 2>&1)" || rc=$?
[[ $rc -ne 0 && "$out" == *"mcsdaDefender.cfg (the tree has its own"* ]] || fail "own file: rc $rc, output: $out"
same_tree "$WORK/tree.own" "$T" || fail "a refused installation changed the tree"
"$INSTALL" --force "$T" >/dev/null
cmp -s "$SRC/Config/Policies/mcsdaDefender.cfg" "$T/Config/Policies/mcsdaDefender.cfg" || fail "--force did not overwrite"
"$INSTALL" --uninstall "$T" >/dev/null
same_tree "$WORK/tree.own" "$T" || fail "uninstall after --force did not restore the team's file"

step "a provider conflict in threads.cfg is refused"
sed 's/{representation = FieldBall; provider = FieldBallProvider;},/&\
      {representation = DefenderPolicy; provider = TeamPolicyProvider;},/' \
  "$WORK/tree.orig/Config/Scenarios/Default/threads.cfg" >"$T/Config/Scenarios/Default/threads.cfg"
cp -a "$T" "$WORK/tree.conflict"
rc=0; out="$("$INSTALL" "$T" 2>&1)" || rc=$?
[[ $rc -ne 0 && "$out" == *"DefenderPolicy is provided by TeamPolicyProvider"* ]] || fail "conflict: rc $rc, output: $out"
same_tree "$WORK/tree.conflict" "$T" || fail "a refused installation changed the tree"

step "a tree with defender cards: before each, or in their place with --replace"
R="$WORK/roles"
make_tree "$R" "$DECK_ROLES"
cp -a "$R" "$WORK/roles.orig"
"$INSTALL" "$R" >/dev/null
expected_deck="$(printf '%s' "$DECK_ROLES" | sed 's/^    DefenderoneCard$/    MCSDADefenderCard,\n&/')"
[[ "$(cat "$R/Config/Scenarios/Default/BehaviorControl/gameplayCard.cfg")" == "$expected_deck" ]] \
  || fail "roles deck: MCSDADefenderCard not just before DefenderoneCard"
"$INSTALL" --uninstall "$R" >/dev/null
same_tree "$WORK/roles.orig" "$R" || fail "roles tree not restored"
"$INSTALL" --replace "$R" >/dev/null
expected_deck="$(printf '%s' "$DECK_ROLES" | sed 's/^    DefenderoneCard$/    MCSDADefenderCard/')"
[[ "$(cat "$R/Config/Scenarios/Default/BehaviorControl/gameplayCard.cfg")" == "$expected_deck" ]] \
  || fail "--replace: DefenderoneCard not replaced"
"$INSTALL" --uninstall "$R" >/dev/null
same_tree "$WORK/roles.orig" "$R" || fail "roles tree not restored after --replace"

echo "install-plugin: all checks passed"
