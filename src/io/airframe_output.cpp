// Result files of the airframe normal modes: frequencies, mode data (eq. 92), generalized masses, summary.json.
#include "io/airframe_output.hpp"

#include "core/output.hpp"

namespace ff::io {

using airframe::AirframeModes;

void write_airframe_modes(const std::vector<AirframeModes>& result, const std::filesystem::path& dir,
                          const UnitSystem& u) {
  begin_output(dir);
  const Dim per_length{-1, 0, 0};
  const bool elastic = !result.empty() && result.front().elastic_fuselage;
  std::vector<CsvColumn> freq_columns{CsvColumn::degrees("conversion_angle"), CsvColumn::plain("mode"),
                                      CsvColumn::hertz("frequency"), CsvColumn::fixed("frequency", "rad/s", 1.0),
                                      CsvColumn::plain("share_wing_beam"), CsvColumn::plain("share_wing_chord"),
                                      CsvColumn::plain("share_wing_torsion"), CsvColumn::plain("share_wing_axial"),
                                      CsvColumn::plain("share_pylon_pitch"), CsvColumn::plain("share_pylon_yaw")};
  if (elastic)
    for (const char* c : {"share_fuselage_vertical", "share_fuselage_lateral", "share_fuselage_torsion"})
      freq_columns.push_back(CsvColumn::plain(c));
  CsvTable freq(freq_columns);
  // elastic fuselage only: mode translations at the response points (per unit q)
  CsvTable points({CsvColumn::degrees("conversion_angle"), CsvColumn::plain("mode"), CsvColumn::plain("crew_phi_X"),
                   CsvColumn::plain("crew_phi_Y"), CsvColumn::plain("crew_phi_Z"), CsvColumn::plain("cg_phi_X"),
                   CsvColumn::plain("cg_phi_Y"), CsvColumn::plain("cg_phi_Z")});
  CsvTable ca({CsvColumn::degrees("conversion_angle"), CsvColumn::plain("mode"), CsvColumn::plain("phi_XA"),
               CsvColumn::plain("phi_YA"), CsvColumn::plain("phi_ZA"), CsvColumn::quantity("phi_psiA", per_length),
               CsvColumn::quantity("phi_thetaA", per_length)});
  CsvTable strips({CsvColumn::degrees("conversion_angle"), CsvColumn::plain("mode"), CsvColumn::plain("strip"),
                   CsvColumn::quantity("span", dim::length), CsvColumn::plain("phi_x"), CsvColumn::plain("phi_z"),
                   CsvColumn::quantity("phi_theta", per_length)});
  CsvTable gm({CsvColumn::degrees("conversion_angle"), CsvColumn::plain("mode"),
               CsvColumn::quantity("generalized_mass_fe", dim::mass),
               CsvColumn::quantity("generalized_mass_eq95", dim::mass), CsvColumn::plain("relative_difference")});
  nlohmann::json doc;
  doc["analysis"] = "airframe normal modes (finite-element beam wing, rigid pylon; AFFDL-TR-71-7 II.A.3, IV.A.3.a)";
  doc["units"] = u.name;
  doc["mode_data_note"] =
      "per unit normal coordinate q (a length): translations are ratios, rotations per length; the largest "
      "translation of a wing node, the conversion axis or the hub is 1";
  for (const auto& r : result) {
    nlohmann::json a;
    a["conversion_angle_deg"] = r.conversion_angle / kDegToRad;
    a["rigid_body_modes_removed"] = r.rigid_body_modes_removed;
    a["degrees_of_freedom"] = r.dof_count;
    for (std::size_t k = 0; k < r.modes.size(); ++k) {
      const auto& md = r.modes[k];
      const double n = static_cast<double>(k + 1);
      std::vector<double> row{r.conversion_angle, n, md.frequency, md.frequency};
      for (double s : md.strain_energy_share) row.push_back(s);
      if (elastic) {
        for (double s : md.fuselage_strain_energy_share) row.push_back(s);
        points.add_row({r.conversion_angle, n, md.crew_station[0], md.crew_station[1], md.crew_station[2],
                        md.cg_station[0], md.cg_station[1], md.cg_station[2]});
      }
      freq.add_values(row);
      ca.add_row({r.conversion_angle, n, md.ca.phi_x, md.ca.phi_y, md.ca.phi_z, md.ca.phi_psi, md.ca.phi_theta});
      for (std::size_t s = 0; s < md.strips.phi_x.size(); ++s)
        strips.add_row({r.conversion_angle, n, static_cast<double>(s + 1), r.strip_span[s], md.strips.phi_x[s],
                        md.strips.phi_z[s], md.strips.phi_theta[s]});
      const double rel = md.generalized_mass > 0 ? md.generalized_mass_eq95 / md.generalized_mass - 1.0 : 0.0;
      gm.add_row({r.conversion_angle, n, md.generalized_mass, md.generalized_mass_eq95, rel});
      const double mass_f = 1.0 / u.to_si_factor(dim::mass);
      const double rot_f = 1.0 / u.to_si_factor(per_length);
      a["modes"].push_back({{"mode", k + 1},
                            {"name", md.name},
                            {"frequency_hz", md.frequency / (2 * kPi)},
                            {"generalized_mass_fe", md.generalized_mass * mass_f},
                            {"generalized_mass_eq95", md.generalized_mass_eq95 * mass_f},
                            {"phi_XA", md.ca.phi_x},
                            {"phi_YA", md.ca.phi_y},
                            {"phi_ZA", md.ca.phi_z},
                            {"phi_psiA", md.ca.phi_psi * rot_f},
                            {"phi_thetaA", md.ca.phi_theta * rot_f}});
    }
    doc["conversion_angles"].push_back(a);
  }
  doc["units_of"] = {{"generalized_mass", u.label(dim::mass)}, {"rotation_mode_data", u.label(per_length)}};
  freq.write(dir / "airframe_frequencies.csv", u);
  ca.write(dir / "airframe_ca_mode_data.csv", u);
  strips.write(dir / "airframe_strip_mode_data.csv", u);
  gm.write(dir / "airframe_generalized_mass.csv", u);
  if (elastic) points.write(dir / "airframe_fuselage_points.csv", u);
  write_json(dir / "summary.json", doc);
}

}  // namespace ff::io
