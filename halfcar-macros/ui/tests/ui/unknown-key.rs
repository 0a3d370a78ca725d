use halfcar_core::{Model, halfcar};

fn main() {
    let car = halfcar!(axle: [2.38, 0.79, -0.79, -2.38]);
    assert_eq!(car.axles(), 4);
}
