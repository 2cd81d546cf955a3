//! Joints by hand (src/ui/joint_sliders.rs), the paper's and the conventional R-R, the steps shown symbolically.

use super::*;

#[wasm_bindgen_test]
async fn joint_sliders_pose_the_chain_by_hand_until_play() {
    let page = Page::open().await;
    page.show_panel("chain").await;
    page.pick("rtt-paper").await;
    page.type_time("4").await;
    let chain = load_builtin("rtt-paper").unwrap();
    let slider = |i: usize| page.find::<HtmlInputElement>(&format!("#joint-{i}"));
    assert!(slider(0).disabled(), "the sliders wait for the checkbox");
    let by_hand: HtmlInputElement = page.find("[data-testid=\"by-hand\"]");
    by_hand.set_checked(true);
    dispatch(&by_hand, "change");
    tick().await;
    assert!(!slider(0).disabled());
    // They start where the motion laws are at t = 4.
    let q = chain.joint_positions(4.0);
    let ranges = chainlab::scene::joint_ranges(&chain, 400);
    for i in 0..3 {
        // A range input rounds to its step.
        let off = (slider(i).value_as_number() - q[i].value).abs();
        assert!(off <= ranges[i].step(), "joint {i}: off by {off}");
        assert_eq!(page.text(&format!("joint-value-{i}")), fixed(q[i].value));
    }
    for (i, value) in [(0, "1.5"), (2, "0.8")] {
        let s = slider(i);
        s.set_value(value);
        dispatch(&s, "input");
        tick().await;
    }
    // The range inputs round to their steps: the values set are what they hold.
    let (phi, eta) = (slider(0).value_as_number(), slider(2).value_as_number());
    assert!((phi - 1.5).abs() <= ranges[0].step() && (eta - 0.8).abs() <= ranges[2].step());
    let joints = vec![
        chainlab::kinematics::Jet::constant(phi),
        chainlab::kinematics::Jet::constant(q[1].value),
        chainlab::kinematics::Jet::constant(eta),
    ];
    let k = chain.evaluate_with_joints(4.0, joints).unwrap();
    page.assert_vector("r_1M", k.r_1m());
    page.assert_vector("v_1M", k.v_1m());
    assert_eq!(page.text("q-0"), fixed(phi));
    assert_eq!(page.text("qd-0"), "0.000000");
    assert_eq!(page.text("v_1M-0"), "0.000000", "held still");
    // eq. (17) with φ12, η34 set and ξ23 = 0.1·4: M at (d4 + η34)(cos φ12, sin φ12), b + ξ23
    assert_close(page.number("r_1M-0"), (0.5 + eta) * phi.cos(), "x_1M");
    assert_close(page.number("r_1M-2"), 0.3 + 0.4, "z_1M");
    // The 3D view shows the pose; the figures hide their markers.
    let scene = page.scene();
    assert!(scene["m"].is_array());
    until("Fig. 7 to hide its markers", || {
        page.layout("fig7")["charts"]
            .as_array()
            .unwrap()
            .iter()
            .all(|c| c["marker"].is_null())
    })
    .await;

    // Play returns to the motion laws.
    page.click("play").await;
    tick().await;
    assert!(!by_hand.checked());
    assert!(slider(0).disabled());
    page.click("play").await;
    let t = page.time();
    page.assert_matches_core(&chain, t);
}

#[wasm_bindgen_test]
async fn the_paper_rr_arm_is_shown_beside_the_conventional_one() {
    let page = Page::open().await;
    page.show_panel("chain").await;
    page.type_time("2").await;
    // φ2 = φ3 = 0.7 at t = 2: the paper's arm is straight, the conventional one bent.
    let (s, c) = 1.4_f64.sin_cos();
    let paper = format!("[{}, {}, {}]", fixed(0.7 * c), fixed(0.7 * s), fixed(0.0));
    let bent = (0.4 * 0.7_f64.cos() + 0.3 * c, 0.4 * 0.7_f64.sin() + 0.3 * s);
    let conventional = format!("[{}, {}, {}]", fixed(bent.0), fixed(bent.1), fixed(0.0));
    assert_eq!(page.text("companion-this"), paper);
    assert_eq!(page.text("companion-other"), conventional);
    page.click("companion-switch").await;
    assert_eq!(page.select().value(), "rr-conventional");
    assert_eq!(page.text("companion-this"), conventional);
    assert_eq!(page.text("companion-other"), paper);
    page.pick("rtt-paper").await;
    assert!(!page.exists("[data-testid=\"companion-this\"]"));
}

#[wasm_bindgen_test]
async fn every_step_is_shown_symbolically_as_the_paper_multiplies_out() {
    let page = Page::open().await;
    // The panel's part is made when the panel is first shown.
    page.show_panel("symbolic").await;
    let t13 = |page: &Page| {
        page.find::<HtmlElement>("[data-testid=\"sym-T_13\"]")
            .inner_html()
    };
    let html = t13(&page);
    assert!(html.starts_with("<math"), "{html}");
    // Fig. 3's T13 is made of cos(q1)*cos(q2)-sin(q1)*sin(q2): with names, φ2 and φ3.
    assert!(html.contains("cos") && html.contains("φ"), "{html}");
    assert!(!html.contains(">q<"), "{html}");
    let labels: HtmlInputElement = page.find("[data-testid=\"use-labels\"]");
    labels.set_checked(true);
    dispatch(&labels, "change");
    tick().await;
    let html = t13(&page);
    assert!(html.contains(">q<") && !html.contains("φ"), "{html}");
    assert_eq!(
        page.text("matlab-T_13"),
        "[cos(q1)*cos(q2)-sin(q1)*sin(q2), -cos(q1)*sin(q2)-sin(q1)*cos(q2), 0, \
         cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2; sin(q1)*cos(q2)+cos(q1)*sin(q2), \
         cos(q1)*cos(q2)-sin(q1)*sin(q2), 0, sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2; \
         0, 0, 1, 0; 0, 0, 0, 1]"
    );
    // Simplified: the angle sum is folded, cos(q1 + q2).
    let simplified: HtmlInputElement = page.find("[data-testid=\"rendering-simplified\"]");
    simplified.set_checked(true);
    dispatch(&simplified, "change");
    tick().await;
    assert_eq!(
        page.text("matlab-T_13"),
        "[cos(q1+q2), -sin(q1+q2), 0, l2*cos(q1+q2); sin(q1+q2), cos(q1+q2), 0, \
         l2*sin(q1+q2); 0, 0, 1, 0; 0, 0, 0, 1]"
    );
    assert!(page.exists("[data-testid=\"sym-a_1M\"]"));
}
