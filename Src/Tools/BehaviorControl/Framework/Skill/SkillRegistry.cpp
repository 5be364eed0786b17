/**
 * @file Tools/BehaviorControl/Framework/Skill/SkillRegistry.cpp
 *
 * Creation and linking of skill implementations.
 */

#include "SkillRegistryBase.h"
#include "Tools/BehaviorControl/Framework/FrameHooks.h"
#include <stdexcept>

thread_local SkillRegistry* SkillRegistry::theInstance = nullptr;

bool SkillInterfaceBase::needsReset() const
{
  return lastFrame == 0 || lastFrame + 1 < registry.frame;
}

void SkillInterfaceBase::markExecuted()
{
  lastFrame = registry.frame;
}

std::vector<const SkillImplementationDescriptor*>& SkillImplementationDescriptor::all()
{
  static std::vector<const SkillImplementationDescriptor*> descriptors;
  return descriptors;
}

SkillImplementationRegistration::SkillImplementationRegistration(const SkillImplementationDescriptor& descriptor)
{
  SkillImplementationDescriptor::all().push_back(&descriptor);
}

SkillRegistry::SkillRegistry(const std::map<std::string, std::string>& chosenImplementations, const std::string& source)
{
  Scope scope(*this);
  std::map<std::string, std::vector<std::pair<std::string, SkillImplementationBase*>>> candidates;
  for(const SkillImplementationDescriptor* descriptor : SkillImplementationDescriptor::all())
  {
    implementations.emplace_back(descriptor->create());
    implementationTypes.push_back(descriptor);
    std::vector<SkillImplementsEntry> skills;
    descriptor->getImplements(skills);
    for(const SkillImplementsEntry& entry : skills)
      candidates[entry.skill].emplace_back(descriptor->name, implementations.back().get());
  }
  for(const auto& [skill, implementation] : chosenImplementations)
  {
    const auto c = candidates.find(skill);
    if(c == candidates.end())
      throw std::runtime_error(source + ": skill '" + skill + "' has no implementation");
    if(c->second.size() == 1)
      throw std::runtime_error(source + ": skill '" + skill + "' has only one implementation; it must not be listed");
    bool found = false;
    for(const auto& [name, instance] : c->second)
      if(name == implementation)
      {
        implementationOf[skill] = instance;
        found = true;
      }
    if(!found)
      throw std::runtime_error(source + ": '" + implementation + "' does not implement skill '" + skill + "'");
  }
  for(const auto& [skill, list] : candidates)
  {
    if(list.size() == 1)
      implementationOf[skill] = list.front().second;
    else if(!implementationOf.count(skill))
    {
      std::string names;
      for(const auto& entry : list)
        names += (names.empty() ? "" : ", ") + entry.first;
      throw std::runtime_error(source + ": skill '" + skill + "' has several implementations (" + names + "); choose one in skillImplementations");
    }
  }
  for(auto& [name, skill] : interfaces)
    linkInterface(*skill);
  findFrameHooks();
}

SkillRegistry::SkillRegistry(const SkillRegistry& other) : frame(other.frame), currentFrameTime(other.currentFrameTime)
{
  Scope scope(*this);
  // The interfaces first, so that the implementations' CALLS find them rather than make new ones.
  for(const auto& [name, skill] : other.interfaces)
    interfaces.emplace(name, skill->copyFor(*this));
  std::map<const SkillImplementationBase*, SkillImplementationBase*> copyOf;
  for(std::size_t i = 0; i < other.implementations.size(); ++i)
  {
    implementations.emplace_back(other.implementationTypes[i]->copy(*other.implementations[i]));
    implementationTypes.push_back(other.implementationTypes[i]);
    copyOf[other.implementations[i].get()] = implementations.back().get();
  }
  for(const auto& [skill, implementation] : other.implementationOf)
    implementationOf[skill] = copyOf.at(implementation);
  for(auto& [name, skill] : interfaces)
    linkInterface(*skill);
  findFrameHooks();
}

SkillRegistry::~SkillRegistry()
{
  // Implementations hold references to interfaces: destroy them first.
  implementations.clear();
}

void SkillRegistry::linkInterface(SkillInterfaceBase& skill)
{
  const auto i = implementationOf.find(skill.skillName);
  if(i != implementationOf.end() && !skill.link(*i->second))
    throw std::logic_error("skill implementation " + std::string(i->second->implementationName) + " does not match skill " + skill.skillName);
}

void SkillRegistry::checkImplemented() const
{
  std::string missing;
  for(const auto& [name, skill] : interfaces)
    if(!skill->hasImplementation())
      missing += (missing.empty() ? "" : ", ") + name;
  if(!missing.empty())
    throw std::runtime_error("skills called but not implemented: " + missing);
}

void SkillRegistry::findFrameHooks()
{
  SkillImplementationBase plain("");
  preProcessing.clear();
  postProcessing.clear();
  for(const auto& implementation : implementations)
  {
    if(FrameHooks::overridden(*implementation, plain, &SkillImplementationBase::preProcess))
      preProcessing.push_back(implementation.get());
    if(FrameHooks::overridden(*implementation, plain, &SkillImplementationBase::postProcess))
      postProcessing.push_back(implementation.get());
  }
}

void SkillRegistry::preProcess(unsigned time)
{
  ++frame;
  currentFrameTime = time;
  for(SkillImplementationBase* implementation : preProcessing)
    implementation->preProcess();
}

void SkillRegistry::postProcess()
{
  for(SkillImplementationBase* implementation : postProcessing)
    implementation->postProcess();
}

void SkillRegistry::collectInfo(std::vector<ModuleBase::Info>& info)
{
  for(const SkillImplementationDescriptor* descriptor : SkillImplementationDescriptor::all())
    descriptor->getInfo(info);
}
