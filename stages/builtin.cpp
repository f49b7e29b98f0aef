#include "stages/builtin.h"

#include "stages/agglomerate/agglomerate_stage.h"
#include "stages/assets/objects_stage.h"
#include "stages/assets/pairs_stage.h"
#include "stages/evaluate/evaluate_stage.h"
#include "stages/predict/predict_stage.h"
#include "stages/readers/scannet_reader.h"
#include "stages/report/report_stage.h"
#include "stages/render/render_audit_stage.h"
#include "stages/render/render_pairs_stage.h"
#include "stages/render/render_scenes_stage.h"
#include "stages/scene/assign_stage.h"
#include "stages/synthesize/scenes.h"
#include "stages/train/train_stage.h"

namespace aff {

void registerBuiltinStages(StageRegistry& registry) {
  registry.add(AgglomerateStage::registration());
  registry.add(AssignStage::registration());
  registry.add(EvaluateStage::registration());
  registry.add(ObjectLibraryStage::registration());
  registry.add(PairPosesStage::registration());
  registry.add(PredictStage::registration());
  registry.add(RenderAuditStage::registration());
  registry.add(RenderPairsStage::registration());
  registry.add(ReportStage::registration());
  registry.add(RenderScenesStage::registration());
  registry.add(ScanNetReader::registration());
  registry.add(SyntheticScenes::registration());
  registry.add(TrainStage::registration());
}

}  // namespace aff
