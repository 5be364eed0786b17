/**
 * @file Modules/BehaviorControl/BehaviorControl/BehaviorControl.cpp
 *
 * Creates the skill and card registries and plays the root card once per frame.
 */

#include "BehaviorControl.h"
#include "Tools/Messages.h"
#include "Platform/File.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Module/ParameterRulesRegistry.h"
#include "Tools/Streams/InStreams.h"

MAKE_MODULE(BehaviorControl, behaviorControl, &BehaviorControl::addBehaviorInfo);

MAKE_PARAMETER_RULES(BehaviorControl, BehaviorControlModule::Parameters, parameters, rules)
{
  std::vector<std::string> cards;
  for(const auto* descriptor : CardRegistry::descriptors())
    cards.emplace_back(descriptor->name);
  rules.oneOf("rootCard", parameters.rootCard, cards);
}

namespace
{
  /** Skill -> the names of its implementations, of all linked into the program. */
  std::map<std::string, std::vector<std::string>> implementationsOfSkills()
  {
    std::map<std::string, std::vector<std::string>> implementations;
    for(const SkillImplementationDescriptor* descriptor : SkillImplementationDescriptor::all())
    {
      std::vector<SkillImplementsEntry> skills;
      descriptor->getImplements(skills);
      for(const SkillImplementsEntry& entry : skills)
        implementations[entry.skill].emplace_back(descriptor->name);
    }
    return implementations;
  }

  /** A choice must name a skill of several implementations and one of them. */
  void checkSkillChoices(const InMap& stream, const SkillsConfiguration& configuration)
  {
    const std::map<std::string, std::vector<std::string>> implementations = implementationsOfSkills();
    std::vector<std::string> choosable;
    for(const auto& [skill, names] : implementations)
      if(names.size() > 1)
        choosable.push_back(skill);
    ParameterRules rules(stream);
    for(std::size_t i = 0; i < configuration.skillImplementations.size(); ++i)
    {
      const SkillImplementationChoice& choice = configuration.skillImplementations[i];
      const std::string at = "skillImplementations[" + std::to_string(i) + "].";
      rules.oneOf(at + "skill", choice.skill, choosable);
      const auto names = implementations.find(choice.skill);
      if(names != implementations.end() && names->second.size() > 1)
        rules.oneOf(at + "implementation", choice.implementation, names->second);
    }
    rules.check();
  }

  std::map<std::string, std::string> loadSkillChoices(std::string& path)
  {
    path = File::findConfigFile("BehaviorControl/skills.cfg");
    if(path.empty())
      throw ConfigError(Messages::notOnSearchPath("BehaviorControl/skills.cfg"));
    SkillsConfiguration configuration;
    InMapFile stream(path);
    stream >> configuration;
    checkSkillChoices(stream, configuration);
    std::map<std::string, std::string> choices;
    for(const SkillImplementationChoice& choice : configuration.skillImplementations)
      choices[choice.skill] = choice.implementation;
    return choices;
  }
}

BehaviorControl::BehaviorControl() : theArmMotionRequest(Blackboard::getInstance().alloc<ArmMotionRequest>("ArmMotionRequest")),
                                     theMotionRequest(Blackboard::getInstance().alloc<MotionRequest>("MotionRequest"))
{
  std::string skillsFile;
  const std::map<std::string, std::string> choices = loadSkillChoices(skillsFile);
  skillRegistry = std::make_unique<SkillRegistry>(choices, skillsFile);
  SkillRegistry::Scope skillScope(*skillRegistry);
  cardRegistry = std::make_unique<CardRegistry>();
  theActivitySkill = &skillRegistry->getSkill<Skills::ActivitySkill>("Activity");
  theLookForwardSkill = &skillRegistry->getSkill<Skills::LookForwardSkill>("LookForward");
  theStandSkill = &skillRegistry->getSkill<Skills::StandSkill>("Stand");
  skillRegistry->checkImplemented();
  theRootCard = cardRegistry->getCard(rootCard);
  if(!theRootCard)
    throw ConfigError("behaviorControl.cfg: rootCard '" + rootCard + "' is not a card (known cards: " + CardRegistry::listOfNames() + ")");
}

BehaviorControl::BehaviorControl(const BehaviorControl& other) : BehaviorControlBase(other),
                                                                 theArmMotionRequest(Blackboard::getInstance().alloc<ArmMotionRequest>("ArmMotionRequest")),
                                                                 theMotionRequest(Blackboard::getInstance().alloc<MotionRequest>("MotionRequest"))
{
  skillRegistry = std::make_unique<SkillRegistry>(*other.skillRegistry);
  SkillRegistry::Scope skillScope(*skillRegistry);
  cardRegistry = std::make_unique<CardRegistry>(*other.cardRegistry);
  theActivitySkill = &skillRegistry->getSkill<Skills::ActivitySkill>("Activity");
  theLookForwardSkill = &skillRegistry->getSkill<Skills::LookForwardSkill>("LookForward");
  theStandSkill = &skillRegistry->getSkill<Skills::StandSkill>("Stand");
  theRootCard = cardRegistry->getCard(rootCard);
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
  // Arms are only moved by a skill that asks for it in this frame.
  theArmMotionRequest.armMotion[Arms::left] = ArmMotionRequest::none;
  theArmMotionRequest.armMotion[Arms::right] = ArmMotionRequest::none;
  if(theRobotInfo.penalty != PENALTY_NONE)
  {
    // A penalised robot stands high and looks ahead; no card is played (as in B-Human).
    (*theActivitySkill)(BehaviorStatus::unknown);
    (*theLookForwardSkill)();
    (*theStandSkill)(true);
  }
  else
    theRootCard->call();
  theMotionRequest.ballEstimate = theBallModel.estimate;
  theMotionRequest.ballEstimateTimestamp = theBallModel.timeWhenLastSeen;
  theMotionRequest.ballTimeWhenLastSeen = theBallModel.timeWhenLastSeen;
  cardRegistry->postProcess();
  skillRegistry->postProcess();
}

void BehaviorControl::update(ActivationGraph& graph)
{
  // The cards played in this frame (beforeUpdates() ran just before), written over the last
  // frame's nodes so that their strings keep their memory; a node that shows the same card and
  // state as in the last frame (the same static names) is left as it is.
  const std::vector<CardActivation>& activations = cardRegistry->activations;
  if(graph.graph.size() != graphWritten.size())
    graphWritten.clear(); // the graph was changed from outside: write every node
  graph.graph.resize(activations.size());
  graphWritten.resize(activations.size(), CardActivation{nullptr, 0, nullptr});
  for(std::size_t i = 0; i < activations.size(); ++i)
  {
    const CardActivation& activation = activations[i];
    CardActivation& written = graphWritten[i];
    ActivationGraph::Node& node = graph.graph[i];
    if(written.card != activation.card || written.state != activation.state)
    {
      node.option = activation.card;
      node.state = activation.state ? activation.state : "";
      node.optionTime = 0;
      node.stateTime = 0;
      node.parameters.clear();
      written = activation;
    }
    node.depth = activation.depth;
  }
}
