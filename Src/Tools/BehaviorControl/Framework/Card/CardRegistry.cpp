/**
 * @file Tools/BehaviorControl/Framework/Card/CardRegistry.cpp
 *
 * Implementation of the card registry and CardBase::call().
 */

#include "CardRegistryBase.h"
#include "Tools/BehaviorControl/Framework/FrameHooks.h"

void CardBase::call()
{
  CardRegistryBase& r = *registry;
  if(lastFrame == 0 || lastFrame + 1 < r.frame)
    reset();
  lastFrame = r.frame;
  r.activations.push_back({cardName, r.depth, nullptr});
  ++r.depth;
  execute();
  --r.depth;
}

void CardBase::setCardState(const char* state)
{
  for(auto i = registry->activations.rbegin(); i != registry->activations.rend(); ++i)
    if(i->card == cardName)
    {
      i->state = state;
      return;
    }
}

unsigned CardBase::getCurrentFrameTime() const
{
  return registry->currentFrameTime;
}

void CardRegistryBase::createCards(const std::vector<const CardDescriptor*>& descriptors)
{
  for(const CardDescriptor* descriptor : descriptors)
  {
    cards.emplace_back(descriptor->create());
    cards.back()->registry = this;
    cardTypes.push_back(descriptor);
  }
  findFrameHooks();
}

void CardRegistryBase::copyCards(const CardRegistryBase& other)
{
  for(std::size_t i = 0; i < other.cards.size(); ++i)
  {
    cards.emplace_back(other.cardTypes[i]->copy(*other.cards[i]));
    cards.back()->registry = this;
    cardTypes.push_back(other.cardTypes[i]);
  }
  findFrameHooks();
}

void CardRegistryBase::findFrameHooks()
{
  struct PlainCard : public CardBase
  {
    PlainCard() : CardBase("") {}
    void execute() override {}
  } plain;
  preProcessing.clear();
  postProcessing.clear();
  for(const auto& card : cards)
  {
    if(FrameHooks::overridden<CardBase>(*card, plain, &CardBase::preProcess))
      preProcessing.push_back(card.get());
    if(FrameHooks::overridden<CardBase>(*card, plain, &CardBase::postProcess))
      postProcessing.push_back(card.get());
  }
}

CardBase* CardRegistryBase::getCard(const std::string& name) const
{
  for(const auto& card : cards)
    if(name == card->cardName)
      return card.get();
  return nullptr;
}

void CardRegistryBase::preProcess(unsigned time)
{
  ++frame;
  currentFrameTime = time;
  activations.clear();
  depth = 0;
  for(CardBase* card : preProcessing)
    card->preProcess();
}

void CardRegistryBase::postProcess()
{
  for(CardBase* card : postProcessing)
    card->postProcess();
}
