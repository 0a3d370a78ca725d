//! One generated layout per N: the paper's 4x4 and 8x8, then axles 1.2 m apart.

use halfcar_core::halfcar;

halfcar! {
    /// 2 axles.
    pub struct Gen2 { axles: [2.38, -2.38] }
}

halfcar! {
    /// 4 axles.
    pub struct Gen4 { axles: [2.38, 0.79, -0.79, -2.38] }
}

halfcar! {
    /// 8 axles.
    pub struct Gen8 { axles: [4.2, 3, 1.8, 0.6, -0.6, -1.8, -3, -4.2] }
}

halfcar! {
    /// 16 axles.
    pub struct Gen16 { axles: [9, 7.8, 6.6, 5.4, 4.2, 3, 1.8, 0.6, -0.6, -1.8, -3, -4.2, -5.4, -6.6, -7.8, -9] }
}

halfcar! {
    /// 32 axles.
    pub struct Gen32 { axles: [18.6, 17.4, 16.2, 15, 13.8, 12.6, 11.4, 10.2, 9, 7.8, 6.6, 5.4, 4.2, 3, 1.8, 0.6, -0.6, -1.8, -3, -4.2, -5.4, -6.6, -7.8, -9, -10.2, -11.4, -12.6, -13.8, -15, -16.2, -17.4, -18.6] }
}
