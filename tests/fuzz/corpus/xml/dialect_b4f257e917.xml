<scene>
    <group>
        <translate time="10">
            <point X="1" Y="0" Z="1" />
            <point X="0.707" Y="0.707" Z="1" />
            <point X="0" Y="1" Z="1" />
            <point X="-1" Z="1" />
        </translate>
        <models><model file="teapot_10.3d" /></models>
    </group>
</scene>