#include "engine/store/contact_rows.h"

#include <cmath>
#include <string_view>

namespace studyrun::store {

namespace {

void BindOptional(Statement& s, int index, const std::optional<double>& v) {
  if (v)
    s.Bind(index, *v);
  else
    s.BindNull(index);
}

}  // namespace

ContactRowWriter::ContactRowWriter(Database& db)
    : clear_families_(db, "DELETE FROM contact_family_rows WHERE case_id = ?"),
      clear_bands_(db, "DELETE FROM contact_band_rows WHERE case_id = ?"),
      clear_rolling_(db, "DELETE FROM contact_rolling_rows WHERE case_id = ?"),
      clear_receptance_(db, "DELETE FROM contact_receptance_points WHERE case_id = ?"),
      clear_curve_(db, "DELETE FROM contact_curve_points WHERE case_id = ?"),
      family_(db,
              "INSERT INTO contact_family_rows (case_id, family, max_frequency_hz, band_count, whip_hz, onset_rpm,"
              " sign_change_hz) VALUES (?,?,?,?,?,?,?)"),
      band_(db,
            "INSERT INTO contact_band_rows (case_id, family, k, low_hz, high_hz, low_rpm, high_rpm, clipped)"
            " VALUES (?,?,?,?,?,?,?,?)"),
      rolling_(db,
               "INSERT INTO contact_rolling_rows (case_id, contacts, simultaneous, reason, ratio_spread)"
               " VALUES (?,?,?,?,?)"),
      receptance_(db,
                  "INSERT INTO contact_receptance_points (case_id, i, frequency_hz, k, l, re_m_per_n, im_m_per_n)"
                  " VALUES (?,?,?,?,?,?,?)"),
      curve_(db,
             "INSERT INTO contact_curve_points (case_id, family, contact, i, frequency_hz, mu_required, re_s_m_per_n,"
             " im_s_m_per_n) VALUES (?,?,?,?,?,?,?,?)") {}

void ContactRowWriter::Clear(int64_t id) {
  for (Statement* s : {&clear_families_, &clear_bands_, &clear_rolling_, &clear_receptance_, &clear_curve_})
    s->Bind(1, id).Run();
}

void ContactRowWriter::Reset() {
  for (Statement* s : {&family_, &band_, &rolling_, &receptance_, &curve_}) s->Reset();
}

void ContactRowWriter::Write(const results::CaseResult& r) {
  if (!r.contact_families) return;
  const auto& c = *r.contact_families;
  const int64_t id = r.case_id;
  rolling_.Bind(1, id).Bind(2, static_cast<int64_t>(c.contacts)).Bind(3, static_cast<int64_t>(c.simultaneous ? 1 : 0));
  if (c.reason.empty())
    rolling_.BindNull(4);
  else
    rolling_.Bind(4, std::string_view(c.reason));
  rolling_.Bind(5, c.ratio_spread).Run();
  for (const auto& f : c.families) {
    family_.Bind(1, id).Bind(2, std::string_view(f.name)).Bind(3, f.max_frequency_hz);
    family_.Bind(4, static_cast<int64_t>(f.bands.size()));
    BindOptional(family_, 5, f.whip_hz);
    BindOptional(family_, 6, f.onset_rpm);
    BindOptional(family_, 7, f.sign_change_hz);
    family_.Run();
    for (size_t k = 0; k < f.bands.size(); ++k) {
      const auto& b = f.bands[k];
      band_.Bind(1, id).Bind(2, std::string_view(f.name)).Bind(3, static_cast<int64_t>(k + 1)).Bind(4, b.low_hz);
      band_.Bind(5, b.high_hz).Bind(6, f.band_rpm[k].first).Bind(7, f.band_rpm[k].second).Bind(8, b.clipped ? 1 : 0);
      band_.Run();
    }
    // Each contact's points numbered 1.. in frequency order, as friction_curve's.
    int i = 0;
    size_t contact = 0;
    for (const auto& p : f.curve) {
      i = p.contact == contact ? i + 1 : 1;
      contact = p.contact;
      curve_.Bind(1, id).Bind(2, std::string_view(f.name)).Bind(3, static_cast<int64_t>(p.contact)).Bind(4, i);
      curve_.Bind(5, p.point.frequency_hz);
      BindOptional(curve_, 6, std::isfinite(p.point.mu_required) ? std::optional(p.point.mu_required) : std::nullopt);
      curve_.Bind(7, p.point.re_s).Bind(8, p.point.im_s).Run();
    }
  }
  for (const auto& p : c.receptance) {
    receptance_.Bind(1, id).Bind(2, p.i).Bind(3, p.frequency_hz).Bind(4, static_cast<int64_t>(p.k));
    receptance_.Bind(5, static_cast<int64_t>(p.l)).Bind(6, p.s.real()).Bind(7, p.s.imag()).Run();
  }
}

}  // namespace studyrun::store
