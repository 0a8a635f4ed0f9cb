<world>
<camera><position x="9" y="9" z="9" /></camera>
<lights><light type="point" posX="1" /></lights>
<group><models><model file="sphere_1_4_4.3d" /></models></group>
</world>