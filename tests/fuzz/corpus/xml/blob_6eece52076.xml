<world>
    <group><models><model file="sphere_1_10_10.3d" /></models></group>
    <group><models><model file="sphere_1_10_10.3d" /></models></group>
</world>