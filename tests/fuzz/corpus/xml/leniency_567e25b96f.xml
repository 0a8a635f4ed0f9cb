<scene>
    <group>
        <translate X="5" />
        <models><model file="a.3d" /></models>
        <translate X="10" />
        <scale X="2" Y="2" Z="2" />
        <models><model file="b.3d" /></models>
        <group>
            <translate X="1" />
            <models><model file="c.3d" /></models>
        </group>
    </group>
</scene>