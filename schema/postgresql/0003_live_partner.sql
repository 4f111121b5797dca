-- Schema version 3, the twin of ../0003_live_partner.sql: a live take names the model that
-- generated its B.
CREATE TABLE live_partner (
  take_id bigint PRIMARY KEY REFERENCES take (id),
  model_id bigint NOT NULL REFERENCES model (id)
);
CREATE FUNCTION pairlab_live_partner_take_is_live() RETURNS trigger
LANGUAGE plpgsql AS $$
BEGIN
  IF NOT EXISTS (SELECT 1 FROM take WHERE id = NEW.take_id AND source = 'live') THEN
    RAISE EXCEPTION 'only live takes have a live partner'
      USING ERRCODE = 'integrity_constraint_violation';
  END IF;
  RETURN NEW;
END $$;
CREATE TRIGGER live_partner_only_live_takes BEFORE INSERT ON live_partner
FOR EACH ROW EXECUTE FUNCTION pairlab_live_partner_take_is_live();
CREATE TRIGGER live_partner_is_fixed BEFORE UPDATE OR DELETE ON live_partner
FOR EACH ROW EXECUTE FUNCTION pairlab_refuse('a live take''s model never changes');
