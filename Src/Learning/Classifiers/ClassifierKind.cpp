/**
 * @file Learning/Classifiers/ClassifierKind.cpp
 */

#include "ClassifierKind.h"
#include <stdexcept>

namespace
{
  const char* const names[] = {"tree", "forest", "knn", "mlp"};
}

std::string classifierName(ClassifierKind kind)
{
  return names[static_cast<int>(kind)];
}

ClassifierKind classifierKind(const std::string& name)
{
  for(int i = 0; i < 4; ++i)
    if(name == names[i])
      return static_cast<ClassifierKind>(i);
  throw std::invalid_argument("unknown classifier '" + name + "' (tree, forest, knn or mlp)");
}

bool isExportable(ClassifierKind kind)
{
  return kind == ClassifierKind::decisionTree || kind == ClassifierKind::randomForest;
}
