/**
 * @file Learning/Classifiers/ClassifierKind.h
 *
 * The kinds of classifier the trainer and the experiments can learn, and their names.
 */

#pragma once

#include <string>

enum class ClassifierKind
{
  decisionTree,
  randomForest,
  kNearest,
  mlp,
};

/** The command line name of a kind: tree, forest, knn, mlp. */
std::string classifierName(ClassifierKind kind);

/** The kind of a command line name. Throws std::invalid_argument for an unknown name. */
ClassifierKind classifierKind(const std::string& name);

/** Whether a kind can be exported to a DefenderPolicy (trees and forests). */
bool isExportable(ClassifierKind kind);
