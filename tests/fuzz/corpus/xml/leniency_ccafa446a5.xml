<scene>
    <group>
        <translate X="1" />
        <rotate angle="10" axisY="1" />
        <translate X="2" />
        <models><model file="a.3d" /></models>
        <models><model file="b.3d" /></models>
        <group><models><model file="c.3d" /></models></group>
        <scale X="2" />
    </group>
</scene>