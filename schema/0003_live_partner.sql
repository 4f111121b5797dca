-- Schema version 3: a live take whose B a model generated while A was tracked (`pairlab live
-- --record`, the studio's Live page) names that model, so the take leads back to its run and
-- can be played back and scored against it later.
--
-- A table of its own, not take.generated_by_model: take's CHECK reserves that column for
-- generated takes, SQLite cannot change a CHECK in place, and rebuilding the table that every
-- frame refers to, in every study, is the riskier upgrade for one fact about a few takes.
CREATE TABLE live_partner (
  take_id INTEGER PRIMARY KEY REFERENCES take (id),
  model_id INTEGER NOT NULL REFERENCES model (id)
);
CREATE TRIGGER live_partner_only_live_takes BEFORE INSERT ON live_partner
WHEN NOT EXISTS (SELECT 1 FROM take WHERE id = NEW.take_id AND source = 'live')
BEGIN SELECT RAISE(ABORT, 'only live takes have a live partner'); END;
CREATE TRIGGER live_partner_is_fixed_update BEFORE UPDATE ON live_partner
BEGIN SELECT RAISE(ABORT, 'a live take''s model never changes'); END;
CREATE TRIGGER live_partner_is_fixed_delete BEFORE DELETE ON live_partner
BEGIN SELECT RAISE(ABORT, 'a live take''s model never changes'); END;
