/**
 * @file Simulation/Robots/SimulatedTeamCommunication.cpp
 */

#include "SimulatedTeamCommunication.h"
#include <algorithm>

SimulatedTeamCommunication::SimulatedTeamCommunication(const SimModel& model, std::uint64_t seed) : model(model), random(seed), nextSend(model.robots.size(), 0), store(model.robots.size(), std::vector<Teammate>(model.robots.size())),
                                                                                                    has(model.robots.size(), std::vector<bool>(model.robots.size(), false)), fresh(has), changed(model.robots.size(), false), received(model.robots.size(), 0)
{
  // Robots do not all send in the same frame.
  for(std::size_t i = 0; i < nextSend.size(); ++i)
    nextSend[i] = static_cast<unsigned>(i * 37 % std::max(1, model.perception.teamMessageInterval));
}

Teammate& SimulatedTeamCommunication::post(unsigned now, int robot)
{
  nextSend[robot] = now + static_cast<unsigned>(std::max(1, model.perception.teamMessageInterval));
  Message& message = inTransit.pushBack();
  const bool oracle = model.perception.oracle;
  message.arrival = now + (oracle ? 0u : static_cast<unsigned>(std::max(0, model.perception.teamMessageDelay)));
  message.sender = robot;
  return message.content;
}

void SimulatedTeamCommunication::deliver(unsigned now)
{
  while(!inTransit.empty() && inTransit.front().arrival <= now)
  {
    const Message& message = inTransit.front();
    const int team = model.robots[message.sender].team;
    for(std::size_t receiver = 0; receiver < model.robots.size(); ++receiver)
    {
      if(static_cast<int>(receiver) == message.sender || model.robots[receiver].team != team)
        continue;
      if(!model.perception.oracle && random.chance(model.perception.teamMessageDropRate))
        continue;
      store[receiver][message.sender] = message.content;
      store[receiver][message.sender].timeWhenLastPacketReceived = now;
      if(!has[receiver][message.sender])
        fresh[receiver].assign(model.robots.size(), true); // a new sender moves the entries after it
      has[receiver][message.sender] = true;
      fresh[receiver][message.sender] = true;
      changed[receiver] = true;
      ++received[receiver];
    }
    inTransit.popFront();
  }
}

bool SimulatedTeamCommunication::receive(int robot, TeamData& teamData)
{
  if(!changed[robot])
    return false;
  changed[robot] = false;
  // The fresh entries assigned over those there (their obstacle lists keep their capacity), appended past them.
  std::size_t teammates = 0;
  teamData.numberOfActiveTeammates = 0;
  for(std::size_t sender = 0; sender < model.robots.size(); ++sender)
    if(has[robot][sender])
    {
      if(teammates >= teamData.teammates.size())
        teamData.teammates.push_back(store[robot][sender]);
      else if(fresh[robot][sender])
        teamData.teammates[teammates] = store[robot][sender];
      fresh[robot][sender] = false;
      ++teammates;
      teamData.numberOfActiveTeammates += store[robot][sender].isPenalized ? 0 : 1;
    }
  teamData.teammates.resize(teammates);
  teamData.receivedMessages = received[robot];
  return true;
}
