<world><group><models>
    <model file="sphere_1_10_10.3d" />
    <model file="sphere_1.0_10_10.3d" />
    <model file="sphere_1.5_10_10.3d" />
</models></group></world>