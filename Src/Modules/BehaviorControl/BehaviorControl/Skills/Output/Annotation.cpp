/**
 * @file Annotation.cpp
 *
 * This file implements the skill that annotates the log. This host keeps no log annotations, so
 * the skill only remembers the last text (as B-Human's does, to annotate changes only).
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include <string>

SKILL_IMPLEMENTATION(AnnotationImpl,
{,
  IMPLEMENTS(Annotation),
});

class AnnotationImpl : public AnnotationImplBase
{
  void execute(const Annotation& p) override
  {
    lastAnnotation = p.annotation;
  }

  void reset(const Annotation&) override
  {
    lastAnnotation.clear();
  }

  std::string lastAnnotation; /**< The most recent annotation. */
};

MAKE_SKILL_IMPLEMENTATION(AnnotationImpl);
