<world>
<window width="300" height="200" />
<camera><position x="3" y="4" z="6" /><lookAt x="0" y="0" z="0" /></camera>
<group>
<models><model file="sphere_1_12_8.3d" /><model file="box_2_1.3d" /></models>
</group>
</world>
