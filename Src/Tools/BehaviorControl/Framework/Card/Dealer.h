/**
 * @file Tools/BehaviorControl/Framework/Card/Dealer.h
 *
 * Decks of cards (configured in .cfg files as {sticky = false; cards = [A, B];}) and the
 * priority-list dealer of B-Human 2021.
 */

#pragma once

#include "Tools/BehaviorControl/Framework/Card/CardBase.h"
#include "Tools/Streams/InOut.h"
#include <stdexcept>
#include <string>
#include <vector>

/** A deck: card names in priority order; unknown names are a configuration error. */
template<typename Registry> struct DeckOfCards : public Streamable
{
  bool sticky = false; /**< Keep the current card until its postconditions hold. */
  std::vector<std::string> cards; /**< Card names, highest priority first. */

  /**
   * The i-th card of the current robot's registry (looked up once; the cached card is kept while
   * cards[i] equals the name it was looked up by, so that assigning cards directly still works).
   */
  CardBase* operator[](std::size_t i) const
  {
    const unsigned long long registry = Registry::theInstance ? Registry::theInstance->id : 0;
    if(resolvedFor != registry || resolved.size() != cards.size())
    {
      resolved.assign(cards.size(), {});
      resolvedFor = registry;
    }
    Resolved& entry = resolved[i];
    if(!entry.card || cards[i] != entry.name) // std::string == std::string: the sizes first, then the bytes
    {
      entry.card = Registry::theInstance ? Registry::theInstance->getCard(cards[i]) : nullptr;
      entry.name = cards[i];
    }
    if(!entry.card)
      throw std::logic_error("card '" + cards[i] + "' does not exist");
    return entry.card;
  }

  bool contains(const CardBase* card) const
  {
    for(std::size_t i = 0; i < cards.size(); ++i)
      if((*this)[i] == card)
        return true;
    return false;
  }

  void serialize(In* in, Out* out) override
  {
    Streaming::streamIt(in, out, "sticky", sticky);
    Streaming::streamIt(in, out, "cards", cards);
    resolved.clear();
    if(in)
      for(const std::string& name : cards)
        if(!Registry::isKnown(name))
          in->reportError("unknown card '" + name + "' (known cards: " + Registry::listOfNames() + ")");
  }

private:
  struct Resolved
  {
    CardBase* card = nullptr;
    std::string name; /**< The name it was looked up by. */
  };
  mutable std::vector<Resolved> resolved; /**< The cards of the names, once looked up. */
  mutable unsigned long long resolvedFor = 0; /**< The id of the registry they were looked up in. */
};

/**
 * Deals from a deck: (1) a sticky deck keeps the previous card while its postconditions are
 * false; (2) otherwise the first card whose preconditions hold, where the previous card also
 * qualifies while its postconditions are false.
 */
class PriorityListDealer
{
public:
  /** Forgets the previous card (call it in the parent card's reset()). */
  void reset() { lastCard = nullptr; }

  template<typename Registry> CardBase* deal(const DeckOfCards<Registry>& deck)
  {
    rebind<Registry>();
    if(deck.sticky && lastCard && deck.contains(lastCard) && !lastCard->postconditions())
      return lastCard;
    for(std::size_t i = 0; i < deck.cards.size(); ++i)
    {
      CardBase* card = deck[i];
      if(card->preconditions() || (card == lastCard && !card->postconditions()))
        return remember<Registry>(card);
    }
    throw std::logic_error("no card of the deck [" + names(deck) + "] can be dealt");
  }

private:
  CardBase* lastCard = nullptr;
  const char* lastCardName = nullptr; /**< Its name, ... */
  unsigned long long lastCardRegistry = 0; /**< ... and the id of its registry: a copied dealer (MatchSnapshot) finds its card in the copy's registry. */

  template<typename Registry> CardBase* remember(CardBase* card)
  {
    lastCardName = card->cardName;
    lastCardRegistry = Registry::theInstance ? Registry::theInstance->id : 0;
    return lastCard = card;
  }

  template<typename Registry> void rebind()
  {
    if(lastCard && Registry::theInstance && lastCardRegistry != Registry::theInstance->id)
    {
      lastCard = Registry::theInstance->getCard(lastCardName);
      lastCardRegistry = Registry::theInstance->id;
    }
  }

  template<typename Registry> static std::string names(const DeckOfCards<Registry>& deck)
  {
    std::string result;
    for(const std::string& name : deck.cards)
      result += (result.empty() ? "" : ", ") + name;
    return result;
  }
};
