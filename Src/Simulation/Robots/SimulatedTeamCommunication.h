/**
 * @file Simulation/Robots/SimulatedTeamCommunication.h
 *
 * The team messages of a match: every robot sends its state (pose, ball, behaviour) every
 * teamMessageInterval ms; a message reaches each teammate after teamMessageDelay ms unless it
 * is dropped (teamMessageDropRate, drawn per receiver). A robot's TeamData holds the latest
 * message of each teammate. Its own random generator keeps the world's sequence untouched.
 * Messages in transit are assigned in place into reused slots (ReusingQueue), and a TeamData's
 * entries are assigned over: a steady-state frame allocates nothing here.
 */

#pragma once

#include "Representations/Communication/TeamData.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/ReusingQueue.h"
#include "Simulation/World/SimRandom.h"
#include <vector>

class SimulatedTeamCommunication
{
public:
  SimulatedTeamCommunication(const SimModel& model, std::uint64_t seed);

  /** A new random generator; the messages in transit are kept (MatchSnapshot's continuations). */
  void reseed(std::uint64_t seed) { random.reseed(seed); }

  /** Whether a robot's next message is due. */
  bool isDue(unsigned now, int robot) const { return now >= nextSend[robot]; }

  /** Sends a robot's message (the receivers get it after the delay): returns it to be filled in, valid until the next post() or deliver(). */
  Teammate& post(unsigned now, int robot);

  /** Delivers the messages that have arrived by now. */
  void deliver(unsigned now);

  /**
   * Updates a robot's TeamData if something arrived for it since the last call: only the
   * entries of senders whose message arrived are written (teamData must be what the previous
   * call for this robot left, as the robot's own TeamData is).
   * @return Whether it changed.
   */
  bool receive(int robot, TeamData& teamData);

private:
  struct Message
  {
    unsigned arrival;
    int sender;
    Teammate content;
  };

  const SimModel& model;
  SimRandom random;
  std::vector<unsigned> nextSend;
  ReusingQueue<Message> inTransit;
  std::vector<std::vector<Teammate>> store; /**< [receiver][sender] */
  std::vector<std::vector<bool>> has;
  std::vector<std::vector<bool>> fresh; /**< [receiver][sender]: store's entry not yet in the receiver's TeamData. */
  std::vector<bool> changed;
  std::vector<unsigned> received;
};
