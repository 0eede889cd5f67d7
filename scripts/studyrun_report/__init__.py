"""studyrun report: one self-contained HTML page of a study database
(scripts/report, or `studyrun report DB`). One module per part of the page."""
