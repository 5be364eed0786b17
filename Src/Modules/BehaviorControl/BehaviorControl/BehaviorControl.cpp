/**
 * @file Modules/BehaviorControl/BehaviorControl/BehaviorControl.cpp
 *
 * Creates the skill and card registries and plays the root card once per frame.
 */

#include "BehaviorControl.h"
#include "Platform/File.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Streams/InStreams.h"

MAKE_MODULE(BehaviorControl, behaviorControl, &BehaviorControl::addBehaviorInfo);

namespace
{
  std::map<std::string, std::string> loadSkillChoices(std::string& path)
  {
    path = File::findConfigFile("BehaviorControl/skills.cfg");
    if(path.empty())
      throw ConfigError("BehaviorControl/skills.cfg: not found on the configuration search path");
    SkillsConfiguration configuration;
    InMapFile stream(path);
    stream >> configuration;
    std::map<std::string, std::string> choices;
    for(const SkillImplementationChoice& choice : configuration.skillImplementations)
      choices[choice.skill] = choice.implementation;
    return choices;
  }
}

BehaviorControl::BehaviorControl() :
  theMotionRequest(Blackboard::getInstance().alloc<MotionRequest>("MotionRequest")),
  theHeadMotionRequest(Blackboard::getInstance().alloc<HeadMotionRequest>("HeadMotionRequest")),
  theBehaviorStatus(Blackboard::getInstance().alloc<BehaviorStatus>("BehaviorStatus"))
{
  std::string skillsFile;
  const std::map<std::string, std::string> choices = loadSkillChoices(skillsFile);
  skillRegistry = std::make_unique<SkillRegistry>(choices, skillsFile);
  SkillRegistry::Scope skillScope(*skillRegistry);
  cardRegistry = std::make_unique<CardRegistry>();
  skillRegistry->checkImplemented();
  theRootCard = cardRegistry->getCard(rootCard);
  if(!theRootCard)
    throw ConfigError("behaviorControl.cfg: rootCard '" + rootCard + "' is not a card (known cards: " + CardRegistry::listOfNames() + ")");
}

BehaviorControl::~BehaviorControl()
{
  // Cards call skills: destroy them first.
  cardRegistry.reset();
  skillRegistry.reset();
}

void BehaviorControl::addBehaviorInfo(std::vector<ModuleBase::Info>& info)
{
  CardRegistry::collectInfo(info);
  SkillRegistry::collectInfo(info);
}

void BehaviorControl::beforeUpdates()
{
  SkillRegistry::Scope skillScope(*skillRegistry);
  CardRegistry::Scope cardScope(*cardRegistry);
  skillRegistry->preProcess(theFrameInfo.time);
  cardRegistry->preProcess(theFrameInfo.time);
  if(theRobotInfo.penalty != PENALTY_NONE)
  {
    // A penalised robot stands and looks ahead; no card is played (as B-Human's module does it).
    theMotionRequest.motion = MotionRequest::stand;
    theHeadMotionRequest.mode = HeadMotionRequest::panTiltMode;
    theHeadMotionRequest.pan = 0.f;
    theHeadMotionRequest.tilt = 0.f;
    theBehaviorStatus.activity = BehaviorStatus::unknown;
  }
  else
    theRootCard->call();
  cardRegistry->postProcess();
  skillRegistry->postProcess();

  activationGraph.graph.clear();
  for(const CardActivation& activation : cardRegistry->activations)
  {
    ActivationGraph::Node node;
    node.option = activation.card;
    node.depth = activation.depth;
    node.state = activation.state ? activation.state : "";
    activationGraph.graph.push_back(node);
  }
}

void BehaviorControl::update(ActivationGraph& graph)
{
  graph = activationGraph;
}
