#include "catalog.h"

namespace pneuma {

const StageSpec& measure_stage_spec() {
  using T = ParamSpec::Type;
  using K = PortSpec::Kind;
  static const StageSpec spec{
      .name = "measure",
      .version = "4",  // 4: with --fourdct, D along L1-L3 and MTDDCD read off the phase images (D_field_mm, mtddcd_field_mm beside); 3: D along L1-L3 where the moved diaphragm crosses the line (Eulerian); 2: a CPR solve's heart curves (frames' heart values, metrics "cpr"), peak = peak compression, the loading surface's displacement
      .summary = "motion metrics (rib angles, diaphragm D and D/D1 along L1-L3, MTDDCD, lung volume, landmark statistics) from a simulation, displacement fields or landmark pairs",
      .inputs =
          {
              {.name = "model", .help = "model.vtu from pneuma-fibres: the reference geometry (needed for results and fields)", .required = false},
              {.name = "landmarks", .help = "landmarks.json from pneuma-fibres: rib node sets, L1-L3, dome apex, point a (needed for results and fields)", .required = false},
              {.name = "results", .help = "a solve's results folder (results.pvd): the simulated motion", .kind = K::Directory, .required = false},
              {.name = "probes", .help = "that solve's probes.csv: lung volume, air in, alveolar and pleural pressure carried into the metrics; of a CPR solve (heart columns) also the heart's volume and pressure, and every step's curves with their summary as metrics \"cpr\"", .required = false},
              {.name = "fields", .help = "folder of displacement fields displacement_NN.nii.gz (phase NN to the reference phase 00: a registered 4D-CT or the phantom's ground truth)", .kind = K::Directory, .required = false},
              {.name = "fourdct", .help = "with fields of a 4D-CT: its folder of phase images phase_NN (00 the reference), to read D along L1-L3 and MTDDCD off the lung's floor in each image, as the thesis did (the fields' own values kept as D_field_mm, mtddcd_field_mm)", .kind = K::Directory, .required = false},
              {.name = "tissue", .help = "tissue.nii.gz of the reference phase (with fields: rib voxels and lung voxels)", .required = false},
              {.name = "pairs", .help = "landmark files: DIR-Lab .txt in phase order (the first is the reference; needs dirlab_spacing_mm) or one CSV in mm with x_ref,y_ref,z_ref,x,y,z", .required = false, .multiple = true},
          },
      .outputs =
          {
              {.name = "metrics", .help = "metrics.json: per frame rib angles, D, D/D1, MTDDCD, sternum, lung volume; the peak-inspiration summary; landmark statistics"},
              {.name = "tables", .help = "folder of CSV tables: ribs.csv, timeline.csv (and landmarks.csv for pairs)", .kind = K::Directory, .required = false},
          },
      .params =
          {
              {.name = "name", .type = T::String, .default_json = "\"\"", .help = "what this motion is, for the report (default: simulation, fields or landmarks)"},
              {.name = "period_s", .type = T::Number, .default_json = "5", .help = "breathing period of the phases (s): phase NN of N is at NN * period / N", .min = 0.01, .max = 100},
              {.name = "phases", .type = T::Integer, .default_json = "0", .help = "phases in the whole breath (0: the number of field files, or 10 for DIR-Lab)", .min = 0, .max = 1000},
              {.name = "dirlab_spacing_mm", .type = T::NumberList, .default_json = "[]", .help = "voxel spacing of the DIR-Lab case (mm, x y z), e.g. [0.97, 0.97, 2.5]", .min = 1e-3, .max = 100},
          },
  };
  return spec;
}

}  // namespace pneuma
