/**
 * @file Learning/Training/MCSDAParametersFile.h
 *
 * Reads the MCSDA parameters with the framework's strict .cfg reading (unknown or missing
 * attributes are ConfigErrors naming file and line): the trainer's own from mcsda.cfg, and what
 * the defender decides from where the robots read it, on the learner scenario's configuration
 * search path: decisionPeriod from defenderActionProvider.cfg (DefenderActionProvider's
 * parameters), motion from
 * BehaviorControl/mcsdaDefenderCard.cfg. The back-ends' files are looked for in Rollouts/ next
 * to mcsda.cfg. Every value's range is checked here (ParameterRules), so that every reader of
 * mcsda.cfg (train, match --search) accepts the same files.
 */

#pragma once

#include "MCSDAParameters.h"
#include <string>
#include <vector>

/** False if `file` cannot be read; throws ConfigError for bad content or a missing defender file. */
bool readMCSDAParameters(const std::string& configDirectory, const std::string& file, MCSDAParameters& parameters);

/**
 * Reads a preset over parameters read before (InMapOverlayFile: the attributes it has replace
 * theirs, each checked as in mcsda.cfg) and the defender's files again; false if `file` cannot be
 * read; throws ConfigError for bad content.
 */
bool readMCSDAPreset(const std::string& configDirectory, const std::string& file, MCSDAParameters& parameters);

/** The file of a preset: NAME is CONFIG/Learning/Presets/NAME.cfg, a name with '/' or ending in .cfg a file as given. */
std::string presetFile(const std::string& configDirectory, const std::string& preset);

/** The presets in CONFIG/Learning/Presets/, sorted by name (without .cfg). */
std::vector<std::string> presetNames(const std::string& configDirectory);

/** readMCSDAPreset of the preset NAME or FILE (presetFile); "" if done, else the message for an unreadable one (it names the presets there are). */
std::string applyPreset(const std::string& configDirectory, const std::string& preset, MCSDAParameters& parameters);

/** DefenderActionProvider's decisionPeriod on the current robot's search path (a file:line ConfigError if out of its range). */
int readDecisionPeriod();

/** Reads again what the defender decides, for the scenario now in parameters.learnerScenario (after it was changed). */
void readDefenderParameters(const std::string& configDirectory, MCSDAParameters& parameters);
