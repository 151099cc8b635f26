// What `heavelab-cli operability` prints once its lanes have run: per lane the study line, the
// cell table and, from a scatter diagram, the operable fraction (with its bound when cells were
// not run) and the days a year each lane gains on lane A; or all of it as one JSON object.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "model/io/scenario.h"
#include "model/study/operability.h"
#include "model/study/operable_fraction.h"
#include "model/study/scatter_diagram.h"

namespace heavelab::cli {

struct OperabilityLane {
    std::string letter;  // "A", "B", ...
    Scenario scenario;
    study::OperabilityStudy study;
    std::vector<study::CellSummary> cells;
    study::OperableFraction fraction;  // meaningful when study.fromScatter()
};

// "0.8123" or "0.7900 to 0.8123" (the bound), with the days a year.
std::string fractionText(const study::OperableFraction& f);

void printOperabilityText(std::ostream& out, const std::vector<OperabilityLane>& lanes,
                          const study::ScatterDiagram* scatter, const std::string& shardNote);
// {"scatter": {...}, "criterion", "seeds", "duration_s", "lanes": [{"lane", "id", "study",
//  "operable_fraction", "operable_fraction_upper", "probability_not_run", "cells": [...]}]}
void printOperabilityJson(std::ostream& out, const std::vector<OperabilityLane>& lanes,
                          const study::ScatterDiagram* scatter);

}  // namespace heavelab::cli
