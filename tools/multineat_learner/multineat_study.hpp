#pragma once

/// @file
/// What the two tools share: MultiNEAT with the study's parameters, and a MultiNEAT genome as
/// morphodev's importer reads it.

#include "Genome.h"
#include "Parameters.h"
#include "morphodev/neat/multineat_import.hpp"

namespace multineat_study {

/// The parameters the study's Python sets (config/evolution_config.py of the authors'
/// repository), in its order; everything else keeps MultiNEAT's default.
inline NEAT::Parameters study_parameters() {
  NEAT::Parameters p;
  p.PopulationSize = 50;
  p.DynamicCompatibility = true;
  p.MinSpecies = 2;
  p.MaxSpecies = 7;
  p.InnovationsForever = true;
  p.YoungAgeTreshold = 5;
  p.YoungAgeFitnessBoost = 1.0;
  p.SpeciesMaxStagnation = 50;  // the Python binding's SpeciesDropoffAge
  p.StagnationDelta = 0.0;
  p.OldAgeTreshold = 30;
  p.OldAgePenalty = 1.0;
  p.KillWorstAge = 40;
  p.SurvivalRate = 0.3;
  p.CrossoverRate = 0.6;
  p.KillWorstSpeciesEach = 20;
  p.OverallMutationRate = 0.1;
  p.MultipointCrossoverRate = 0.5;
  p.RouletteWheelSelection = false;
  p.InterspeciesCrossoverRate = 0.001;
  p.DetectCompetetiveCoevolutionStagnation = true;
  p.RecurrentProb = 0.1;
  p.SplitRecurrent = true;
  p.MutateAddLinkProb = 0.5;
  p.RecurrentLoopProb = 0.01;
  p.MutateRemLinkProb = 0.01;
  p.MutateAddNeuronProb = 0.5;
  p.SplitLoopedRecurrent = false;
  p.MutateAddLinkFromBiasProb = 0.0;
  p.MutateRemSimpleNeuronProb = 0.0;
  p.MutateWeightsProb = 0.5;
  p.MutateWeightsSevereProb = 0.1;
  p.WeightMutationRate = 0.9;
  p.WeightMutationMaxPower = 1.0;
  p.WeightReplacementMaxPower = 1.0;
  p.MutateActivationAProb = 0.0;
  p.MutateActivationBProb = 0.0;
  p.ActivationAMutationMaxPower = 0.0;
  p.ActivationBMutationMaxPower = 0.0;
  p.TimeConstantMutationMaxPower = 0.0;
  p.BiasMutationMaxPower = 1.0;
  p.MutateNeuronTimeConstantsProb = 0.0;
  p.MutateNeuronBiasesProb = 0.1;
  p.MaxWeight = 10.0;
  p.MinNeuronBias = -10.0;
  p.MaxNeuronBias = 10.0;
  p.EliteFraction = 0.02;
  p.ExcessCoeff = 1.0;
  p.DisjointCoeff = 1.0;
  p.BiasDiffCoeff = 2.0;
  p.CompatTreshold = 2.0;
  p.WeightDiffCoeff = 2.0;
  p.ActivationADiffCoeff = 0.0;
  p.ActivationBDiffCoeff = 0.0;
  p.TimeConstantDiffCoeff = 0.0;
  p.CompatTresholdModifier = 0.1;
  p.ActivationFunctionDiffCoeff = 0.0;
  p.CompatTreshChangeInterval_Generations = 1;
  p.MinActivationA = 1.0;
  p.MaxActivationA = 1.0;
  p.MinActivationB = 0.0;
  p.MaxActivationB = 0.0;
  p.ActivationFunction_Tanh_Prob = 0.0;
  p.ActivationFunction_SignedStep_Prob = 0.0;
  p.ActivationFunction_SignedSigmoid_Prob = 0.0;
  p.ActivationFunction_UnsignedSigmoid_Prob = 1.0;
  return p;
}

/// The genome as morphodev's importer reads it from a MultiNEAT archive.
inline morphodev::neat::MultiNeatGenome to_imported(NEAT::Genome& g) {
  morphodev::neat::MultiNeatGenome out;
  out.format = "archive";
  out.id = static_cast<int>(g.GetID());
  for (const NEAT::NeuronGene& n : g.m_NeuronGenes) {
    morphodev::neat::MultiNeatNeuron m;
    m.id = n.ID();
    m.type = static_cast<int>(n.Type());
    m.a = n.m_A;
    m.b = n.m_B;
    m.time_constant = n.m_TimeConstant;
    m.bias = n.m_Bias;
    m.activation = static_cast<int>(n.m_ActFunction);
    m.split_y = n.SplitY();
    out.neurons.push_back(m);
  }
  for (const NEAT::LinkGene& l : g.m_LinkGenes) {
    morphodev::neat::MultiNeatLink m;
    m.from = l.FromNeuronID();
    m.to = l.ToNeuronID();
    m.innovation = l.InnovationID();
    m.recurrent = l.IsRecurrent();
    m.weight = l.GetWeight();
    out.links.push_back(m);
  }
  out.num_inputs = static_cast<int>(g.NumInputs());
  out.num_outputs = static_cast<int>(g.NumOutputs());
  return out;
}

}  // namespace multineat_study
