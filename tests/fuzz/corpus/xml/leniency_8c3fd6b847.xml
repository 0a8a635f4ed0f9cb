<scene><group>
    <rotate time="" angle="90" axisZ="1" />
    <translate time="" X="1" />
    <models><model file="a.3d" /></models>
</group></scene>