use isocaster::model::{self, CasterParams};
use isocaster::objective::{self, Metric, ObjectiveConfig, Steering, Workspace};
use isocaster::opspace::{self, Sym2};
use isocaster::{dynamics, kinematics};
use nalgebra::{Matrix2, Matrix3, DMatrix};

struct Lcg(u64);
impl Lcg { fn u(&mut self) -> f64 { self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); (self.0 >> 11) as f64 / (1u64 << 53) as f64 } fn r(&mut self, a: f64, b: f64) -> f64 { a + (b - a) * self.u() } }

fn rp(g: &mut Lcg) -> CasterParams { CasterParams { b: g.r(0.01,0.1), r: g.r(0.01,0.1), h: g.r(0.2,0.4), t: g.r(0.025,0.036), w: g.r(0.05,0.2), m1: g.r(1.0,2.6), m2: g.r(3.0,4.6), m3: g.r(10.0,50.0) } }
fn cond(m: &Matrix3<f64>) -> f64 { kinematics::condition_number(&DMatrix::from_column_slice(3,3,m.as_slice())) }

#[test]
fn explore() {
    let mut g = Lcg(12345);
    let (mut e_inv, mut e_lit, mut e_alt, mut e_lpi, mut e_rpi, mut e_v, mut e_w, mut e_sym, mut e_symv) = (0.0f64,0.0f64,0.0f64,0.0f64,0.0f64,0.0f64,0.0f64,0.0f64,0.0f64);
    let mut cj = 0.0f64; let mut cm = 0.0f64;
    for _ in 0..20000 {
        let p = rp(&mut g);
        let beta = g.r(-7.0, 7.0); let phi = g.r(-7.0, 7.0);
        let j = kinematics::jacobian_b(&p, beta, phi);
        let ji = j.try_inverse().unwrap();
        let jc = kinematics::jacobian_b_inverse(&p, beta, phi);
        e_inv = e_inv.max((ji - jc).norm() / jc.norm());
        cj = cj.max(cond(&j));
        let a = dynamics::joint_inertia(&p, phi);
        let ai = a.try_inverse().unwrap();
        let m = j * ai * j.transpose();
        cm = cm.max(cond(&m));
        let lit = m.try_inverse().unwrap();
        let l = opspace::lambda(&p, beta, phi);
        e_lit = e_lit.max((lit - l).norm() / l.norm());
        let alt = ji.transpose() * a * ji;
        e_alt = e_alt.max((alt - l).norm() / l.norm());
        let jv = j.fixed_view::<2,3>(0,0).into_owned();
        let lv = (jv * ai * jv.transpose()).try_inverse().unwrap();
        let lvc = opspace::lambda_v(&p, beta, phi);
        e_v = e_v.max((lv - lvc).norm() / lvc.norm());
        let jw = nalgebra::RowVector3::new(1.0, 0.0, 1.0);
        let lw = 1.0 / (jw * ai * jw.transpose())[0];
        e_w = e_w.max((lw - opspace::lambda_w(&p, phi)).abs() / lw);
        let n = 2 + (g.u() * 5.0) as usize;
        let betas: Vec<f64> = (0..n).map(|_| g.r(0.0, 6.3)).collect();
        let phis: Vec<f64> = (0..n).map(|_| g.r(-3.2, 3.2)).collect();
        let lpi = kinematics::left_pseudo_inverse(&p, &betas, &phis).unwrap();
        let aug = kinematics::augmented_inverse(&p, &betas, &phis);
        e_lpi = e_lpi.max((&lpi * &aug - DMatrix::<f64>::identity(3,3)).norm());
        let rpi = kinematics::right_pseudo_inverse(&p, beta, phi);
        e_rpi = e_rpi.max((kinematics::actuated_inverse(&p, beta, phi) * rpi - Matrix2::identity()).norm());
        let d1 = opspace::lambda(&p, 0.0, phi + std::f64::consts::PI);
        let d0 = opspace::lambda(&p, 0.0, phi);
        e_sym = e_sym.max((d1 - d0).norm() / d0.norm());
        let v1 = opspace::lambda_v(&p, 0.0, phi + std::f64::consts::PI);
        let v0 = opspace::lambda_v(&p, 0.0, phi);
        e_symv = e_symv.max((v1 - v0).norm() / v0.norm());
    }
    println!("inv {e_inv:e} lit {e_lit:e} alt {e_alt:e} lpi {e_lpi:e} rpi {e_rpi:e} v {e_v:e} w {e_w:e} sym3 {e_sym:e} symv {e_symv:e} condJ {cj:e} condM {cm:e}");
    let p = CasterParams::thesis();
    let li = dynamics::LinkInertias::of(&p);
    let (i1,i2,i3) = (li.i1, li.i2, li.i3);
    let (m1,m2,m3,b,r,h) = (p.m1,p.m2,p.m3,p.b,p.r,p.h);
    for phi in [0.0f64, 0.5, 1.0, 2.0] {
        let c = phi.cos();
        let num = (i1+i2+m1*r*r)*m3*m3*h*h*c*c + (m2*m2*m3+m2*m3*m3)*b*b*h*h + 8.0*m2*b*b*m3*i3 + (i1+i2+m1*r*r)*m2*m3*h*h + 4.0*m1*r*r*(m2+m3)*i3 + 4.0*(i1*m3+i2*m2)*i3 + 4.0*(i2*m3+i1*m2)*i3 + 4.0*(m3*m3+m2*m2)*b*b*i3;
        let den = (m2+m3)*((m2+m3)*b*b + m1*r*r + i2 + i1);
        println!("phi {phi}: ours {:.12} thesis {:.12} (/4: {:.12})", opspace::lambda_w(&p, phi), num/den, num/den/4.0);
    }
    for n in [2usize, 3, 4] {
        for st in [Steering::Common, Steering::Heading] {
        let cfg = ObjectiveConfig { samples: 360, metric: Metric::Full, steering: st, ..Default::default() };
        let mut ws = Workspace::new(360);
        let v = objective::evaluate(&p, &if n == 2 { vec![0.0, std::f64::consts::FRAC_PI_2] } else { model::polar_angles(n) }, &cfg, &mut ws);
        println!("full N={n} {st:?} {v:?}");
        }
    }
    let _ = (Sym2::default(), Matrix3::<f64>::zeros());
}
