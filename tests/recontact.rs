//! `stop.until_quiet`: a run continued until `stop.after` R/c have passed with no contact,
//! counting the contacts after the first separation (the Ch. 4 "second touch" check). Its
//! default leaves the JSON and the run as they were.

use restitution::harness::Job;
use restitution::integrate::Method;
use restitution::scene::{presets, InteractionSpec};

/// Model A (triangular disk, R = 10 d0) on the potential wall at v = 0.1 c.
fn scene() -> restitution::scene::SceneSpec {
    presets::model_a(0.1, 0.0, 1000.0, 10.0, Method::VelocityVerlet, presets::model_a_dt(10.0))
}

#[test]
fn the_default_is_left_out_of_the_json_and_counts_nothing() {
    let s = scene();
    assert!(!serde_json::to_string(&s).unwrap().contains("until_quiet"));
    let (o, _) = Job::impact(s).run().unwrap();
    assert!(!o.contains_key("recontacts"), "{o:?}");
}

#[test]
fn a_free_flight_after_separation_counts_no_contact_and_keeps_e() {
    let plain = Job::impact(scene()).run().unwrap().0;
    let mut s = scene();
    s.stop.after = 5.0;
    s.stop.until_quiet = true;
    let (o, _) = Job::impact(s).run().unwrap();
    assert_eq!(o["recontacts"], 0.0);
    assert_eq!((o["recontact_impulse_x"], o["recontact_impulse_y"]), (0.0, 0.0));
    // The run ended `after` R/c after the last contact, and the centre of mass flew freely
    // meanwhile: e as at separation, to rounding.
    assert!(o["t_last_contact"] <= o["t_separation"] + 1e-12, "{o:?}");
    assert!((o["e"] - plain["e"]).abs() < 1e-9, "{} vs {}", o["e"], plain["e"]);
}

#[test]
fn a_bounce_under_gravity_is_counted_with_its_impulse() {
    // g = 0.02 c²/R downwards: the disk rebounds at ≈ e·0.1 c and is back after ≈ 2·0.1/0.02 =
    // 10 R/c; `after` = 30 R/c sees the second touch.
    let mut s = scene();
    s.interactions.push(InteractionSpec::Gravity { body: "disk".into(), g: [0.0, -0.02] });
    s.stop.after = 30.0;
    s.stop.until_quiet = true;
    s.stop.t_max += 30.0;
    let (o, _) = Job::impact(s).run().unwrap();
    assert!(o["recontacts"] >= 1.0, "{o:?}");
    assert!(o["recontact_impulse_y"] > 0.0, "{o:?}");
    assert!(o["t_last_contact"] > o["t_separation"] + 5.0, "{o:?}");
}

#[test]
fn until_quiet_without_after_is_an_error_naming_the_field() {
    let mut s = scene();
    s.stop.until_quiet = true;
    let e = s.validate().unwrap_err();
    assert_eq!(e.name, "stop.until_quiet", "{e}");
}
