#include "engine/store/modal_rows.h"

#include <string_view>

namespace studyrun::store {

ModalRowWriter::ModalRowWriter(Database& db)
    : clear_modes_(db, "DELETE FROM whirl_mode_rows WHERE case_id = ?"),
      clear_shapes_(db, "DELETE FROM mode_shape_rows WHERE case_id = ?"),
      clear_critical_(db, "DELETE FROM critical_speed_rows WHERE case_id = ?"),
      clear_unbalance_(db, "DELETE FROM unbalance_rows WHERE case_id = ?"),
      clear_loads_(db, "DELETE FROM bearing_load_rows WHERE case_id = ?"),
      clear_static_(db, "DELETE FROM static_deflection_rows WHERE case_id = ?"),
      clear_static_loads_(db, "DELETE FROM static_bearing_load_rows WHERE case_id = ?"),
      mode_(db,
            "INSERT INTO whirl_mode_rows (case_id, speed_rpm, whirl, k, frequency_hz, damping_ratio, log_decrement)"
            " VALUES (?,?,?,?,?,?,?)"),
      shape_(db,
             "INSERT INTO mode_shape_rows (case_id, speed_rpm, whirl, k, node, z, x_amplitude, x_phase_deg, y_amplitude,"
             " y_phase_deg) VALUES (?,?,?,?,?,?,?,?,?,?)"),
      critical_(db, "INSERT INTO critical_speed_rows (case_id, k, whirl, speed_rpm, damping_ratio) VALUES (?,?,?,?,?)"),
      unbalance_(db,
                 "INSERT INTO unbalance_rows (case_id, speed_rpm, probe, amplitude_m, phase_deg, major_m, minor_m)"
                 " VALUES (?,?,?,?,?,?,?)"),
      load_(db,
            "INSERT INTO bearing_load_rows (case_id, speed_rpm, bearing, z, major_n, minor_n, x_amplitude_n, x_phase_deg,"
            " y_amplitude_n, y_phase_deg) VALUES (?,?,?,?,?,?,?,?,?,?)"),
      static_(db, "INSERT INTO static_deflection_rows (case_id, node, z, deflection_m) VALUES (?,?,?,?)"),
      static_load_(db, "INSERT INTO static_bearing_load_rows (case_id, bearing, z, load_n) VALUES (?,?,?,?)") {}

void ModalRowWriter::Clear(int64_t id) {
  for (Statement* s : {&clear_modes_, &clear_shapes_, &clear_critical_, &clear_unbalance_, &clear_loads_, &clear_static_,
                       &clear_static_loads_})
    s->Bind(1, id).Run();
}

void ModalRowWriter::Reset() {
  for (Statement* s : {&mode_, &shape_, &critical_, &unbalance_, &load_, &static_, &static_load_}) s->Reset();
}

void ModalRowWriter::Write(const results::CaseResult& r) {
  using analytic::WhirlName;
  const int64_t id = r.case_id;
  if (r.modal) {
    for (const auto& p : r.modal->modes)
      mode_.Bind(1, id).Bind(2, p.speed_rpm).Bind(3, std::string_view(WhirlName(p.whirl))).Bind(4, p.k)
          .Bind(5, p.frequency_hz).Bind(6, p.damping_ratio).Bind(7, p.log_decrement).Run();
    for (const auto& p : r.modal->shapes)
      shape_.Bind(1, id).Bind(2, p.speed_rpm).Bind(3, std::string_view(WhirlName(p.whirl))).Bind(4, p.k).Bind(5, p.node)
          .Bind(6, p.z).Bind(7, p.x_amplitude).Bind(8, p.x_phase_deg).Bind(9, p.y_amplitude).Bind(10, p.y_phase_deg).Run();
    for (const auto& c : r.modal->critical_speeds)
      critical_.Bind(1, id).Bind(2, c.k).Bind(3, std::string_view(WhirlName(c.whirl))).Bind(4, c.speed_rpm)
          .Bind(5, c.damping_ratio).Run();
  }
  if (r.unbalance) {
    for (const auto& p : r.unbalance->response)
      unbalance_.Bind(1, id).Bind(2, p.speed_rpm).Bind(3, p.probe).Bind(4, p.amplitude_m).Bind(5, p.phase_deg)
          .Bind(6, p.major_m).Bind(7, p.minor_m).Run();
    for (const auto& b : r.unbalance->bearing_loads)
      load_.Bind(1, id).Bind(2, b.speed_rpm).Bind(3, b.bearing).Bind(4, b.z).Bind(5, b.major_n).Bind(6, b.minor_n)
          .Bind(7, b.x_amplitude_n).Bind(8, b.x_phase_deg).Bind(9, b.y_amplitude_n).Bind(10, b.y_phase_deg).Run();
  }
  if (r.statics) {
    for (const auto& p : r.statics->deflection) static_.Bind(1, id).Bind(2, p.node).Bind(3, p.z).Bind(4, p.deflection_m).Run();
    for (const auto& b : r.statics->bearing_loads) static_load_.Bind(1, id).Bind(2, b.bearing).Bind(3, b.z).Bind(4, b.load_n).Run();
  }
}

}  // namespace studyrun::store
