/**
 * @file Simulation/Match/MatchLogSearch.h
 *
 * The content of an MCSDA search record, an addition to the match log (Docs/MatchLog.md): plain
 * data, kept here because Learning writes and reads these records and Rendering draws them, and
 * neither may include the other. Their record type and payload are Learning's
 * (Learning/SearchLog/SearchRecordPayload.h). Positions are world coordinates, mm.
 */

#pragma once

#include <cstdint>
#include <vector>

/** A point on the field (world coordinates, mm). */
struct MatchLogPoint
{
  float x = 0.f, y = 0.f;
};

/** One Monte Carlo rollout: its return and where the learner and the ball were at its start and after each step. */
struct MatchLogRollout
{
  float value = 0.f; /**< The summed reward of the rollout */
  std::vector<MatchLogPoint> learner; /**< H + 1 positions */
  std::vector<MatchLogPoint> ball; /**< As many as learner */
};

/** An action a search evaluated and its rollouts. */
struct MatchLogActionValue
{
  std::uint8_t action = 0; /**< DefenderAction::Action */
  float value = 0.f; /**< V(s, a), the mean of its rollouts' values */
  std::vector<MatchLogRollout> rollouts; /**< K of them */
};

/** The Monte Carlo search of one MCSDA decision (the paper's Fig. 2): the actions evaluated in a state and their rollouts. */
struct MatchLogSearch
{
  std::uint32_t time = 0; /**< Of the frame in which the learner decided, ms since the start */
  std::uint16_t iteration = 0; /**< The MCSDA iteration whose roll-in it is */
  std::uint8_t robot = 0; /**< The learner, an index into MatchLogHeader::robots */
  std::int8_t policyAction = -1; /**< The action the current policy chose there, -1 unknown */
  std::uint8_t best = 0; /**< The action of highest value: the state's label */
  std::vector<MatchLogActionValue> actions; /**< In increasing order of action, 1 to 5 of them */
};
